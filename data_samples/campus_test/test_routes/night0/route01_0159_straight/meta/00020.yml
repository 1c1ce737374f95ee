ublox_latitude: 34.6946347
ublox_longitude: 137.4205549
wit_EKF_rpy:
- 0.16737737752793114
- 0.2723422046759843
- -163.86105463704223
whill_local_position_xyz:
- 39.34622086359155
- 14.289410745040499
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.531298105040574
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.348148148148148
sim_time: 44.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012345883257155403
- -0.0004437937991154803
- 0.025142104466220817
wit_linear_acceleration_xyz:
- -0.024493016572853993
- 0.057263544853685
- 9.827909142497484
wit_magnetic_field_xyz:
- -22.8327760339452
- -3.4886448816699036
- -30.560584747635456
sim_true_position_xy:
- 50.540829148470706
- -41.63653461677813
sim_true_heading: -2.8669205323794644
sim_true_latitude: 34.69462467504322
sim_true_longitude: 137.42055159909046
sim_true_wheel_angular_velo:
- 8.174143566315246
- 8.255598679506884
sim_gnss_error_en:
- 0.30134054478725436
- 1.1152438176072141
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
