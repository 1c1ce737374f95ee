ublox_latitude: 34.6957707
ublox_longitude: 137.4186209
wit_EKF_rpy:
- 0.05692939314591168
- 0.3205377832907288
- 113.53921663883554
whill_local_position_xyz:
- 1.132950447701594
- 0.014243853863503641
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.01814646403851995
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.592592592592593
- 6.614814814814815
sim_time: 2.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001665366048987283
- -0.0014827283826294247
- 0.003354050782209525
wit_linear_acceleration_xyz:
- 0.14517837212177556
- 0.011643528755835474
- 9.799199181476766
wit_magnetic_field_xyz:
- -0.9348484507079735
- -36.486824089641026
- -31.420131031642633
sim_true_position_xy:
- -126.87213536419873
- 87.33428312676918
sim_true_heading: 1.9956824531367259
sim_true_latitude: 34.69578724842657
sim_true_longitude: 137.41861530698458
sim_true_wheel_angular_velo:
- 6.601683154296354
- 6.600668250625366
sim_gnss_error_en:
- 0.5115630240922779
- -1.830647384341466
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
