ublox_latitude: 34.6957649
ublox_longitude: 137.4186051
wit_EKF_rpy:
- 0.06008168447252919
- 0.04028082059552008
- 113.8020319508285
whill_local_position_xyz:
- 2.6918750108875753
- 0.04320707475343646
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.02245706450999625
whill_steering: 0.05
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.044444444444444
- 7.103703703703704
sim_time: 3.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013837737122296054
- -0.001308916964925504
- 0.019059215695801858
wit_linear_acceleration_xyz:
- 0.01531242860122149
- 0.02856346005886751
- 9.828541798362776
wit_magnetic_field_xyz:
- -0.9651098270420558
- -37.55705659149959
- -31.657178407622123
sim_true_position_xy:
- -128.2906052176207
- 86.69155089303686
sim_true_heading: 2.000093139141889
sim_true_latitude: 34.69578145447725
sim_true_longitude: 137.41859982578444
sim_true_wheel_angular_velo:
- 7.047957109600915
- 7.10341854723571
sim_gnss_error_en:
- 0.48570765307866204
- -1.831590735934519
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
