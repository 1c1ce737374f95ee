ublox_latitude: 34.6947394
ublox_longitude: 137.4205247
wit_EKF_rpy:
- -0.000966526695658848
- 0.2013917408819238
- 150.72332355259977
whill_local_position_xyz:
- 38.02803536979049
- 0.8743575062931784
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.7486321218956037
whill_steering: 0.39
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.0814814814814815
- 7.296296296296297
sim_time: 33.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015474324881191816
- -0.0028655588795078062
- 0.3913545845384645
wit_linear_acceleration_xyz:
- 0.009830092642098037
- 0.3947847622608357
- 9.847713179596349
wit_magnetic_field_xyz:
- -17.275796880280232
- -25.340538287735303
- -31.22078847698497
sim_true_position_xy:
- 47.44418790609101
- -28.51732379703954
sim_true_heading: 2.6293187035266694
sim_true_latitude: 34.6947429355368
sim_true_longitude: 137.42051780330007
sim_true_wheel_angular_velo:
- 6.060920604845975
- 7.326088098162701
sim_gnss_error_en:
- 0.6284647403638466
- -0.3887178519976613
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.39
- 0.81
sim_perturbation: ''
