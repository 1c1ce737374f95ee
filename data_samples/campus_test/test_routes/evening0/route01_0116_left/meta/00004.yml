ublox_latitude: 34.694756
ublox_longitude: 137.4205576
wit_EKF_rpy:
- 0.0838423560846318
- -0.2922242854009236
- 107.78158745303989
whill_local_position_xyz:
- 35.22611753010099
- 0.0889681401565112
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0012963391138998172
whill_steering: 0.13
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.703703703703704
- 6.7481481481481485
sim_time: 30.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0038709322609009195
- -0.0023301211196455982
- 0.03396200282911176
wit_linear_acceleration_xyz:
- -0.005479576878608772
- 0.050942540339188956
- 9.818192485926483
wit_magnetic_field_xyz:
- 2.637265281559718
- -36.31484499305899
- -31.967176794869605
sim_true_position_xy:
- 49.873927058151494
- -26.91533718082247
sim_true_heading: 1.8789617806095453
sim_true_latitude: 34.6947573761899
sim_true_longitude: 137.4205443214363
sim_true_wheel_angular_velo:
- 6.667848398763702
- 6.788252814305101
sim_gnss_error_en:
- 1.2197277585725752
- -0.1494323235368496
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.13
- 0.8
sim_perturbation: ''
