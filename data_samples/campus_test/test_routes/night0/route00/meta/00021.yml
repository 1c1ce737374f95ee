ublox_latitude: 34.6957824
ublox_longitude: 137.4185798
wit_EKF_rpy:
- -0.2122548017700443
- 0.07552356408026811
- 124.41450184028484
whill_local_position_xyz:
- 4.514425843882601
- 0.10402256772011424
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.18903446962150675
whill_steering: 0.34
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.770370370370371
- 7.644444444444445
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0001507055178849495
- 0.0024610057170896395
- 0.23510763649351857
wit_linear_acceleration_xyz:
- -0.0018825779498666964
- 0.21728959403332718
- 9.857559198668415
wit_magnetic_field_xyz:
- -5.842131971811776
- -33.82024494177181
- -30.85193281100472
sim_true_position_xy:
- -129.929793048248
- 85.91618146019049
sim_true_heading: 2.1672507452145133
sim_true_latitude: 34.69577446486824
sim_true_longitude: 137.41858193567288
sim_true_wheel_angular_velo:
- 6.804696567533639
- 7.568650772781137
sim_gnss_error_en:
- -0.19453345581328702
- 0.8807926116998224
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
