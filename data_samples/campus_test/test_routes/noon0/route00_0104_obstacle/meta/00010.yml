ublox_latitude: 34.6941954
ublox_longitude: 137.4206805
wit_EKF_rpy:
- 0.03271101044128101
- -0.015242345246391542
- 19.343568844097767
whill_local_position_xyz:
- 9.470220126939509
- 21.31463382668815
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6592703334951708
whill_steering: -0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.125925925925927
- 8.162962962962963
sim_time: 28.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001874355729047908
- -0.0006445488330503528
- 0.004669711884268361
wit_linear_acceleration_xyz:
- 0.013725187963509381
- 0.010559801524402947
- 9.826279394759354
wit_magnetic_field_xyz:
- 40.37949694626694
- -10.974213126832122
- -31.442084139367978
sim_true_position_xy:
- 62.01268106897718
- -89.28183619993
sim_true_heading: 0.3181665459245102
sim_true_latitude: 34.6941951859202
sim_true_longitude: 137.4206767985874
sim_true_wheel_angular_velo:
- 8.13484338620699
- 8.14316985134308
sim_gnss_error_en:
- 0.3368673398673174
- 0.02742969815328554
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.98
sim_perturbation: ''
