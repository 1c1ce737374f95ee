ublox_latitude: 34.6957961
ublox_longitude: 137.4186001
wit_EKF_rpy:
- 0.11940756650215484
- -0.20842750003324312
- 115.05765466318041
whill_local_position_xyz:
- 2.7059045484901367
- 0.006570622815116591
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0060137190418687704
whill_steering: 0.03
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.118518518518519
- 7.148148148148149
sim_time: 3.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0001965879320952221
- -0.0026335248645685313
- 0.0036983542081266796
wit_linear_acceleration_xyz:
- -0.01997327903502526
- 0.026863937076436407
- 9.781342910699466
wit_magnetic_field_xyz:
- -1.2921414115717222
- -36.37605936859881
- -32.57528232256846
sim_true_position_xy:
- -128.31499290625192
- 86.72068974624042
sim_true_heading: 1.9834924571964176
sim_true_latitude: 34.69578171714016
sim_true_longitude: 137.41859955961075
sim_true_wheel_angular_velo:
- 7.120590255279911
- 7.144588663290582
sim_gnss_error_en:
- 0.05140684711951643
- 1.60090572690776
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
