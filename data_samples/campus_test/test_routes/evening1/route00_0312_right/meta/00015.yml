ublox_latitude: 34.6947297
ublox_longitude: 137.4204869
wit_EKF_rpy:
- -0.10516984902008658
- -0.334308853677096
- -11.922902542420621
whill_local_position_xyz:
- 6.1964776362807115
- 84.18942091639826
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.101875517926759
whill_steering: -0.23
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.562962962962963
- 7.703703703703704
sim_time: 81.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0047943371048985925
- 0.0006846769267449184
- -0.26103391443960683
wit_linear_acceleration_xyz:
- -0.009388394867239854
- -0.3391431201494183
- 9.816552641014344
wit_magnetic_field_xyz:
- 39.28071441526293
- 4.4957207165768835
- -32.0601845365463
sim_true_position_xy:
- 44.191302614850926
- -28.65655221526597
sim_true_heading: -0.23760085662042574
sim_true_latitude: 34.69474168063742
sim_true_longitude: 137.42048230147873
sim_true_wheel_angular_velo:
- 8.594615959742434
- 7.753701905118102
sim_gnss_error_en:
- 0.41699499988534805
- -1.3299151764949848
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.23
- 0.98
sim_perturbation: ''
