ublox_latitude: 34.6957796
ublox_longitude: 137.4185765
wit_EKF_rpy:
- -0.10564349706941793
- -0.02553164626345845
- 130.56073702671804
whill_local_position_xyz:
- 4.8437225585469585
- 0.16276756662410416
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.29069359946525813
whill_steering: 0.38
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.725925925925926
- 7.725925925925926
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0021919531290855196
- 0.0014791793255909853
- 0.3020209377171572
wit_linear_acceleration_xyz:
- -0.017841037492422822
- 0.3107397931575856
- 9.831835690411296
wit_magnetic_field_xyz:
- -8.631979966734631
- -31.693558044478255
- -31.73921784789116
sim_true_position_xy:
- -130.21082932289488
- 85.72717050901291
sim_true_heading: 2.2701304264045614
sim_true_latitude: 34.69577276103366
sim_true_longitude: 137.41857886844923
sim_true_wheel_angular_velo:
- 6.730557612350672
- 7.705820184584609
sim_gnss_error_en:
- -0.21536751026268072
- 0.7554481022280608
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
