ublox_latitude: 34.6957698
ublox_longitude: 137.4185923
wit_EKF_rpy:
- 0.2600400403666226
- 0.05711001994628062
- 123.01188239773055
whill_local_position_xyz:
- 4.302763727065289
- 0.12180170237688724
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.15809952795876633
whill_steering: 0.31
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.733333333333333
- 7.414814814814815
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016147909446885204
- 0.00027072888032585206
- 0.20192448276841005
wit_linear_acceleration_xyz:
- 0.001302871200122998
- 0.25775118527417457
- 9.840038191353969
wit_magnetic_field_xyz:
- -5.289513962123669
- -34.157726758877665
- -31.491315784030267
sim_true_position_xy:
- -129.74390342348417
- 85.97938293033306
sim_true_heading: 2.135587442134403
sim_true_latitude: 34.69577503460799
sim_true_longitude: 137.41858396447765
sim_true_wheel_angular_velo:
- 6.762578655061161
- 7.415403810069241
sim_gnss_error_en:
- 0.7628001898068898
- -0.5859236310011297
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
