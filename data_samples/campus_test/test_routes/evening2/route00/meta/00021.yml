ublox_latitude: 34.6957923
ublox_longitude: 137.4185887
wit_EKF_rpy:
- 0.05118782217033716
- -0.016162523539464423
- 124.78930014593321
whill_local_position_xyz:
- 4.551464587071641
- 0.1605733964281483
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.20015469307816403
whill_steering: 0.35
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.7481481481481485
- 7.555555555555556
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005010927672520572
- 0.0004140757984463883
- 0.22204719415350962
wit_linear_acceleration_xyz:
- -0.019455694399628395
- 0.25034821216330727
- 9.807274234779275
wit_magnetic_field_xyz:
- -6.741561806291004
- -33.8039825332232
- -32.02068563099602
sim_true_position_xy:
- -129.9697078368045
- 85.83784339285941
sim_true_heading: 2.1782538413758186
sim_true_latitude: 34.69577375870139
sim_true_longitude: 137.4185815000517
sim_true_wheel_angular_velo:
- 6.810000916334092
- 7.541938608721285
sim_gnss_error_en:
- 0.6637575823637831
- 2.0547561549228437
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
