ublox_latitude: 34.6941127
ublox_longitude: 137.4207116
wit_EKF_rpy:
- 0.028789424502142672
- -0.20850597309266714
- 19.292583399923892
whill_local_position_xyz:
- 10.07908349552966
- 12.091007181492357
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6603572746763784
whill_steering: -0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.222222222222223
- 8.155555555555555
sim_time: 21.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015120036726995975
- -0.002157844967678465
- -0.018794127304051698
wit_linear_acceleration_xyz:
- 0.013459084797192206
- -0.018420582916302646
- 9.804894251181205
wit_magnetic_field_xyz:
- 40.71805798813962
- -11.362936783501237
- -31.56455853872265
sim_true_position_xy:
- 64.71424478285232
- -98.136866736129
sim_true_heading: 0.3201266797950284
sim_true_latitude: 34.694115363950026
sim_true_longitude: 137.42070628243528
sim_true_wheel_angular_velo:
- 8.23823412016172
- 8.169439871321709
sim_gnss_error_en:
- 0.49115844045039286
- -0.29212871491788467
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 1.0
sim_perturbation: ''
