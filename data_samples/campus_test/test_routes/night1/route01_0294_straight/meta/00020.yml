ublox_latitude: 34.6942555
ublox_longitude: 137.42068
wit_EKF_rpy:
- -0.10635470098864856
- 0.3254589690417689
- -163.9863230397413
whill_local_position_xyz:
- 39.51859862980845
- 55.705341679764864
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5618667008741751
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.074074074074074
sim_time: 78.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002271235502627191
- -0.0007292291251154049
- -0.007579778924493849
wit_linear_acceleration_xyz:
- 0.04402831271125541
- -0.02608226350848708
- 9.8534738386504
wit_magnetic_field_xyz:
- -22.541070781118435
- -3.431882857037456
- -30.535240233129446
sim_true_position_xy:
- 62.72936562393559
- -81.38370678758211
sim_true_heading: -2.844782603477028
sim_true_latitude: 34.694266381895396
sim_true_longitude: 137.4206846209786
sim_true_wheel_angular_velo:
- 8.123194708211974
- 8.099914200590694
sim_gnss_error_en:
- -0.421469026718038
- -1.211127825040724
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
