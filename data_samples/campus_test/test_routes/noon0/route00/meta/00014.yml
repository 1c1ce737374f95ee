ublox_latitude: 34.6957773
ublox_longitude: 137.4186079
wit_EKF_rpy:
- 0.0724554708036614
- -0.1397055353529951
- 114.85851957746024
whill_local_position_xyz:
- 2.7035704174853743
- 0.021982431344991855
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.017513888759072498
whill_steering: 0.05
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.155555555555556
- 7.2
sim_time: 3.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0018025065801097902
- -0.0015734281670404435
- 0.014471157604524668
wit_linear_acceleration_xyz:
- 0.02394408802977211
- 0.026525080518271186
- 9.819878426077148
wit_magnetic_field_xyz:
- -1.0609251351919928
- -35.98755880050257
- -31.880611014643456
sim_true_position_xy:
- -128.31225279954543
- 86.70493327439824
sim_true_heading: 1.9949888604502224
sim_true_latitude: 34.69578157510715
sim_true_longitude: 137.41859958951886
sim_true_wheel_angular_velo:
- 7.17284946140359
- 7.215533718727303
sim_gnss_error_en:
- 0.7583726681953892
- -0.47767883432395114
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
