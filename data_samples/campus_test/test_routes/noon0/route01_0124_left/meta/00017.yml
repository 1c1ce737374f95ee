ublox_latitude: 34.6947365
ublox_longitude: 137.4205163
wit_EKF_rpy:
- 0.05626093000777206
- -0.2124722250234808
- 157.15256023710032
whill_local_position_xyz:
- 38.02432524925314
- 0.8336201625727812
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.8239704609704543
whill_steering: 0.37
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 5.985185185185186
- 7.133333333333334
sim_time: 35.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017675258288287312
- -0.0022117053976594423
- 0.37929136711226685
wit_linear_acceleration_xyz:
- -0.019343829160211552
- 0.38172176000648067
- 9.764893177022552
wit_magnetic_field_xyz:
- -18.741671099916775
- -22.611563312025417
- -32.40977818160944
sim_true_position_xy:
- 47.36023177524986
- -28.744216417923475
sim_true_heading: 2.7148942022225935
sim_true_latitude: 34.69474089026528
sim_true_longitude: 137.42051688699473
sim_true_wheel_angular_velo:
- 5.984207624278551
- 7.192972457883534
sim_gnss_error_en:
- -0.05225197142660676
- -0.49086839132581517
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.37
- 0.79
sim_perturbation: ''
