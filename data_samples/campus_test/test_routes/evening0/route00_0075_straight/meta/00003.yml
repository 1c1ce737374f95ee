ublox_latitude: 34.6940938
ublox_longitude: 137.4207203
wit_EKF_rpy:
- -0.08905327976385703
- 0.17838234498255978
- 22.33381127380346
whill_local_position_xyz:
- 10.27570690822132
- 10.510021432608017
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.679698756364924
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.237037037037037
sim_time: 19.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001436437002663408
- -0.001098147894240354
- 0.003195675394069993
wit_linear_acceleration_xyz:
- -0.00842973759921745
- -0.01204153213732761
- 9.845257590127803
wit_magnetic_field_xyz:
- 41.25878469668174
- -13.707833643217468
- -31.532540531900715
sim_true_position_xy:
- 65.24131603296344
- -99.65391861762699
sim_true_heading: 0.3424981413854282
sim_true_latitude: 34.6941016887726
sim_true_longitude: 137.42071203470186
sim_true_wheel_angular_velo:
- 8.233680993792497
- 8.2322389498037
sim_gnss_error_en:
- 0.7543859215329507
- -0.8787014913054356
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
