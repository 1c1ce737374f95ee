ublox_latitude: 34.6942053
ublox_longitude: 137.420661
wit_EKF_rpy:
- 0.1930415267044321
- 0.31533434812374145
- 15.860251606645775
whill_local_position_xyz:
- 9.370367966228816
- 24.139858761130892
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6325768629334598
whill_steering: 0.01
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 2.1925925925925926
- 2.185185185185185
sim_time: 31.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007401881312233966
- -0.0033484156154719802
- 0.004974822722733363
wit_linear_acceleration_xyz:
- 0.24603703102952518
- 0.03406391949897888
- 9.804836119505682
wit_magnetic_field_xyz:
- 42.04105509091917
- -10.118661569824646
- -31.896751847087497
sim_true_position_xy:
- 61.19738275778271
- -86.57763395245405
sim_true_heading: 0.2952101851650242
sim_true_latitude: 34.69421956242921
sim_true_longitude: 137.42066790072022
sim_true_wheel_angular_velo:
- 2.187976847536464
- 2.1987372367230744
sim_gnss_error_en:
- -0.6351590753199644
- -1.5769156147535708
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.6
sim_perturbation: ''
