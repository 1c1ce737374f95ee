ublox_latitude: 34.6942824
ublox_longitude: 137.4206693
wit_EKF_rpy:
- -0.02360782727314815
- -0.21884675724865482
- -164.19611618230147
whill_local_position_xyz:
- 39.485379918303686
- 51.73230290689631
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.558428546213464
whill_steering: 0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.251851851851852
sim_time: 75.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0015142073551541206
- -0.0003108676975710304
- -0.0075427258688511925
wit_linear_acceleration_xyz:
- 0.02640952248583571
- -0.012016422262147261
- 9.823144467459624
wit_magnetic_field_xyz:
- -22.494933963643614
- -3.7181828730915054
- -30.394908114407112
sim_true_position_xy:
- 61.563055195783534
- -77.5800190539063
sim_true_heading: -2.847834149419298
sim_true_latitude: 34.69430066950538
sim_true_longitude: 137.42067189227976
sim_true_wheel_angular_velo:
- 8.299480770772766
- 8.279141841510247
sim_gnss_error_en:
- -0.23368643201725864
- -2.0312761534062442
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 1.0
sim_perturbation: ''
