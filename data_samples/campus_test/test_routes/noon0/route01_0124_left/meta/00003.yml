ublox_latitude: 34.6947518
ublox_longitude: 137.4205468
wit_EKF_rpy:
- 0.12071462805194863
- -0.22752690943467987
- 109.37732072076692
whill_local_position_xyz:
- 34.81008497594986
- -0.11249818794609447
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.006945065753713708
whill_steering: 0.08
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.6000000000000005
- 6.577777777777778
sim_time: 31.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00521258761993961
- -0.003027515352453348
- 0.004468850760470596
wit_linear_acceleration_xyz:
- -0.027947013480239345
- 0.023790258604964126
- 9.750302204144269
wit_magnetic_field_xyz:
- 2.2111815517044553
- -35.070786658584765
- -32.29853743557109
sim_true_position_xy:
- 50.12561942479359
- -26.82733277390891
sim_true_heading: 1.8832774542905995
sim_true_latitude: 34.694758169474675
sim_true_longitude: 137.4205470683989
sim_true_wheel_angular_velo:
- 6.622227633213931
- 6.63961512245625
sim_gnss_error_en:
- -0.020603682525576983
- -0.7102595127818205
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.08
- 0.79
sim_perturbation: ''
