ublox_latitude: 34.6947489
ublox_longitude: 137.4205447
wit_EKF_rpy:
- 0.17061027396866318
- 0.2979200461507885
- 109.63646663370733
whill_local_position_xyz:
- 35.05744261762866
- -0.11376693585116039
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0023394344720740444
whill_steering: 0.14
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.555555555555556
- 6.622222222222223
sim_time: 32.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004469725814635595
- -0.003001452971856469
- 0.029692341001233802
wit_linear_acceleration_xyz:
- -0.05080892185977555
- 0.05727381977767143
- 9.771405717109408
wit_magnetic_field_xyz:
- 2.17547643592172
- -35.181666326160865
- -32.256313295824796
sim_true_position_xy:
- 49.88945263657235
- -26.904112482905298
sim_true_heading: 1.8880319326420842
sim_true_latitude: 34.69475747737181
sim_true_longitude: 137.42054449088232
sim_true_wheel_angular_velo:
- 6.56535683676348
- 6.664053774797877
sim_gnss_error_en:
- 0.020849504429393068
- -0.9473295656582388
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.14
- 0.8
sim_perturbation: ''
