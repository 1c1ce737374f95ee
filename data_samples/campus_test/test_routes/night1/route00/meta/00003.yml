ublox_latitude: 34.6957917
ublox_longitude: 137.41862
wit_EKF_rpy:
- 0.032498969629664955
- 0.49511717972517466
- 113.50256639370075
whill_local_position_xyz:
- 0.14169443800452075
- -3.56019650009141e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0006711119212881328
whill_steering: -0.02
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.718518518518519
- 2.7037037037037037
sim_time: 0.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015549781086655924
- 0.0013470461382392418
- -0.004876845896195427
wit_linear_acceleration_xyz:
- 0.603658516723999
- 0.0037445302634730605
- 9.862752641129648
wit_magnetic_field_xyz:
- 0.17868883898709403
- -35.56161723047008
- -32.78920684032066
sim_true_position_xy:
- -125.98058271325087
- 87.73377553211262
sim_true_heading: 1.9775367149172158
sim_true_latitude: 34.695790849675696
sim_true_longitude: 137.41862503740464
sim_true_wheel_angular_velo:
- 2.704879423970605
- 2.69397512413702
sim_gnss_error_en:
- -0.4653071424485441
- 0.09040052087066665
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
