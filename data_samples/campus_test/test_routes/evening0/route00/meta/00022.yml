ublox_latitude: 34.6957557
ublox_longitude: 137.4185814
wit_EKF_rpy:
- 0.00797942234476622
- 0.1339686440900507
- 128.38586924356858
whill_local_position_xyz:
- 4.83466503707849
- 0.26836139071227105
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.27895161310364625
whill_steering: 0.38
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.807407407407408
- 7.688888888888889
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002062349244949061
- -0.002218379289731304
- 0.2771815242484096
wit_linear_acceleration_xyz:
- 0.010361901790594983
- 0.29992417776163544
- 9.824415813030416
wit_magnetic_field_xyz:
- -8.648591058105849
- -34.99005201903937
- -31.111903770537925
sim_true_position_xy:
- -130.16892388147127
- 85.63752425970934
sim_true_heading: 2.256500106224161
sim_true_latitude: 34.695771952942025
sim_true_longitude: 137.4185793258224
sim_true_wheel_angular_velo:
- 6.799802782152659
- 7.687760395348641
sim_gnss_error_en:
- 0.1855543108678855
- -1.7999485204954717
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
