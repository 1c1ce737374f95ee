ublox_latitude: 34.6944642
ublox_longitude: 137.4205829
wit_EKF_rpy:
- -0.09435465110909474
- -0.09310164369631956
- 18.30225861644964
whill_local_position_xyz:
- 7.534431052632087
- 52.88514992786207
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6197254642363483
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.185185185185185
sim_time: 56.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002728961956304336
- 0.002056830555786547
- 0.0001360379374144001
wit_linear_acceleration_xyz:
- 0.02703807210234246
- -0.018080915696871067
- 9.801605734169865
wit_magnetic_field_xyz:
- 41.26962607320569
- -11.066151127416045
- -32.54189242518721
sim_true_position_xy:
- 52.73687304232169
- -58.89979118794991
sim_true_heading: 0.2828430178685548
sim_true_latitude: 34.694469058961474
sim_true_longitude: 137.42057556548332
sim_true_wheel_angular_velo:
- 8.217081693600518
- 8.213800308368327
sim_gnss_error_en:
- 0.6753538596778276
- -0.5413831939926511
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
