ublox_latitude: 34.6947304
ublox_longitude: 137.4204989
wit_EKF_rpy:
- 0.1453696054159434
- 0.10824227134423434
- 1.566286628793371
whill_local_position_xyz:
- 7.047786997072919
- 82.8397988235671
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.3470130206981528
whill_steering: -0.29
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.607407407407408
- 7.800000000000001
sim_time: 78.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -5.576412730518856e-05
- 1.1503732659140444e-05
- -0.24907060841238035
wit_linear_acceleration_xyz:
- -0.00746641650010668
- -0.2832467894938268
- 9.833581838523548
wit_magnetic_field_xyz:
- 41.31606241722198
- -2.386679282668881
- -32.23038161812095
sim_true_position_xy:
- 44.057238368174296
- -30.104449330129803
sim_true_heading: 0.03762143542208829
sim_true_latitude: 34.69472862888166
sim_true_longitude: 137.42048083823335
sim_true_wheel_angular_velo:
- 8.628945911285145
- 7.8268462991008185
sim_gnss_error_en:
- 1.6537318018655662
- 0.2005540848028083
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.29
- 0.99
sim_perturbation: ''
