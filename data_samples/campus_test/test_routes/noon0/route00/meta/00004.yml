ublox_latitude: 34.6957844
ublox_longitude: 137.4186332
wit_EKF_rpy:
- 0.02427423007276698
- -0.1163084271240992
- 113.92153136274894
whill_local_position_xyz:
- 0.2751387098588338
- 0.00028380526662512425
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0016866183212420872
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 4.051851851851852
- 4.044444444444444
sim_time: 1.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016076395608439794
- -0.0011839086974056257
- 0.003793606314834255
wit_linear_acceleration_xyz:
- 0.6976943793214376
- 0.005674576214879627
- 9.811288563080044
wit_magnetic_field_xyz:
- -0.8394787718513095
- -36.11375911266433
- -31.389580085616554
sim_true_position_xy:
- -126.09831298389183
- 87.68270156998936
sim_true_heading: 1.979603598228537
sim_true_latitude: 34.69579038926587
sim_true_longitude: 137.41862375249423
sim_true_wheel_angular_velo:
- 4.048931774738192
- 4.053670763910892
sim_gnss_error_en:
- 0.869509164098614
- -0.6643293514258204
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
