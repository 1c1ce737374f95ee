ublox_latitude: 34.6957986
ublox_longitude: 137.4186208
wit_EKF_rpy:
- 0.14252752629112886
- 0.13577211253969823
- 114.79184778116482
whill_local_position_xyz:
- 1.3864993308209292
- 0.0012262991526582434
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0020852946235139394
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.777777777777778
- 6.807407407407408
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013744714091534474
- -0.0035973969408783627
- 0.0032061889047400286
wit_linear_acceleration_xyz:
- 0.07684104561968322
- 0.029555920777001792
- 9.77302135139958
wit_magnetic_field_xyz:
- -1.0893470138739962
- -35.69264437450344
- -32.58921467262774
sim_true_position_xy:
- -127.1081692641806
- 87.24648352604066
sim_true_heading: 1.9796946378589215
sim_true_latitude: 34.69578645694652
sim_true_longitude: 137.41861273090421
sim_true_wheel_angular_velo:
- 6.785078658145645
- 6.802665435956304
sim_gnss_error_en:
- 0.7389711104013703
- 1.345133064569364
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
