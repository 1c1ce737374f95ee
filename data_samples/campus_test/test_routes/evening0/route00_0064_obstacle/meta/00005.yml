ublox_latitude: 34.6940651
ublox_longitude: 137.4207314
wit_EKF_rpy:
- 0.10700066138889164
- -0.013213677038060197
- 16.08986455529397
whill_local_position_xyz:
- 10.462613188856471
- 7.731555283327486
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5743599774564396
whill_steering: 0.08
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.333333333333334
sim_time: 17.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0004100323984025556
- -0.0010875236926557604
- 0.0484023749585627
wit_linear_acceleration_xyz:
- 0.013377405394718142
- 0.07779136517225799
- 9.826853530479863
wit_magnetic_field_xyz:
- 41.86640918423106
- -10.1936123222501
- -31.578367237441984
sim_true_position_xy:
- 66.0657460985353
- -102.31389325943492
sim_true_heading: 0.2368654354393973
sim_true_latitude: 34.69407771093973
sim_true_longitude: 137.42072103220966
sim_true_wheel_angular_velo:
- 8.181803347932837
- 8.330402402322877
sim_gnss_error_en:
- 0.9492262990577918
- -1.3989149274015076
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.08
- 0.99
sim_perturbation: ''
