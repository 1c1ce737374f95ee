ublox_latitude: 34.6957946
ublox_longitude: 137.418626
wit_EKF_rpy:
- -0.16260145575780047
- 0.27643695341766894
- 113.61154658410216
whill_local_position_xyz:
- 0.45199999731676105
- 3.7989263713757013e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 7.736290390688835e-05
whill_steering: -0.01
whill_throttle: 0.84
whill_LR_wheel_angular_velo:
- 5.044444444444444
- 5.0888888888888895
sim_time: 1.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0016747561370094094
- 0.0032771655115206772
- -0.0010858371757858946
wit_linear_acceleration_xyz:
- 0.46359298291863604
- -0.02905199768771013
- 9.848741541241777
wit_magnetic_field_xyz:
- -0.26836390142677935
- -35.75608552749697
- -31.512718714831248
sim_true_position_xy:
- -126.25641449930505
- 87.61479331386319
sim_true_heading: 1.9779921586984184
sim_true_latitude: 34.69578977710191
sim_true_longitude: 137.41862202697132
sim_true_wheel_angular_velo:
- 5.056097990518262
- 5.056097990518262
sim_gnss_error_en:
- 0.36272527964986173
- 0.5299463773805185
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
