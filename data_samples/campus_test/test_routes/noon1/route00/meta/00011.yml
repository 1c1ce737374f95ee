ublox_latitude: 34.6957746
ublox_longitude: 137.4186154
wit_EKF_rpy:
- 0.23782671373117956
- 0.2682454728533304
- 114.89857261079793
whill_local_position_xyz:
- 1.907314175959786
- 0.008271515254994085
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.013951959140433652
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.022222222222222
- 7.037037037037037
sim_time: 2.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005911345387703419
- -0.0003301942693497376
- 0.00593662664772992
wit_linear_acceleration_xyz:
- 0.00957218873751206
- 0.04576655750485798
- 9.821641617931222
wit_magnetic_field_xyz:
- -0.698223531360576
- -35.447599296915115
- -32.14900632674033
sim_true_position_xy:
- -127.58877710683386
- 87.03019932308753
sim_true_heading: 1.9927275182974729
sim_true_latitude: 34.695784507238955
sim_true_longitude: 137.41860748554302
sim_true_wheel_angular_velo:
- 7.041838931667785
- 7.05658368047282
sim_gnss_error_en:
- 0.7267824388719522
- -1.1041608303087584
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
