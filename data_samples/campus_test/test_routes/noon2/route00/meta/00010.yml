ublox_latitude: 34.6957993
ublox_longitude: 137.4186135
wit_EKF_rpy:
- 0.07508888712589075
- 0.3016588795440757
- 114.92914528786964
whill_local_position_xyz:
- 1.6446929010251354
- 0.0018937239981926212
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.003069729575071976
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.933333333333334
- 6.940740740740741
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007691677742152608
- -0.0031552871518959044
- 0.00017250761295557618
wit_linear_acceleration_xyz:
- 0.048545518399558986
- 0.015565155906912665
- 9.772942421362536
wit_magnetic_field_xyz:
- -0.7768359443930384
- -35.76968072652426
- -32.26920391874461
sim_true_position_xy:
- -127.3442112123619
- 87.14403239788807
sim_true_heading: 1.98081829898209
sim_true_latitude: 34.69578553339336
sim_true_longitude: 137.4186101547383
sim_true_wheel_angular_velo:
- 6.915108347452336
- 6.926702265939429
sim_gnss_error_en:
- 0.3108220526740268
- 1.5319868948316542
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
