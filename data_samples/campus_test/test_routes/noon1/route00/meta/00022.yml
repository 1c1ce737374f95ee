ublox_latitude: 34.6957661
ublox_longitude: 137.4185862
wit_EKF_rpy:
- 0.29223290424845444
- -0.17587895849471938
- 130.71732013000738
whill_local_position_xyz:
- 4.8258864171811995
- 0.2384613840422965
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.2889898393837819
whill_steering: 0.38
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.674074074074074
- 7.614814814814815
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0025474706590595457
- -0.0005602512960901751
- 0.2891879884814895
wit_linear_acceleration_xyz:
- 0.019019872958429312
- 0.35863432849970817
- 9.81555927370918
wit_magnetic_field_xyz:
- -8.758483113643852
- -32.60331899336049
- -31.827771984814365
sim_true_position_xy:
- -130.18370687736783
- 85.65545026436725
sim_true_heading: 2.268746865465056
sim_true_latitude: 34.69577211453029
sim_true_longitude: 137.4185791644769
sim_true_wheel_angular_velo:
- 6.7008120671262805
- 7.630120297704198
sim_gnss_error_en:
- 0.6428697692046101
- -0.6624288842112891
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
