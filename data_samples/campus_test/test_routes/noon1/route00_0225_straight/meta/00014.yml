ublox_latitude: 34.6945284
ublox_longitude: 137.4205671
wit_EKF_rpy:
- 0.3074452623512846
- -0.37042638481423645
- 15.92821714856002
whill_local_position_xyz:
- 7.837668554367064
- 59.76362217865659
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6034177589407086
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.266666666666667
sim_time: 59.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003989518162003079
- -0.0014340846372642897
- 0.00130613513210635
wit_linear_acceleration_xyz:
- -0.014134383191202986
- 0.05277382859153265
- 9.843776660838182
wit_magnetic_field_xyz:
- 41.52409806613271
- -10.030315318176399
- -32.302366935013424
sim_true_position_xy:
- 50.728385557655145
- -52.292117342806485
sim_true_heading: 0.2872747266189144
sim_true_latitude: 34.69452862254022
sim_true_longitude: 137.42055364542847
sim_true_wheel_angular_velo:
- 8.319402301946571
- 8.319151803379166
sim_gnss_error_en:
- 1.2373480726599604
- -0.02764513430252233
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
