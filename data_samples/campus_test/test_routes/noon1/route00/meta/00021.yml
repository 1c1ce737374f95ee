ublox_latitude: 34.6957692
ublox_longitude: 137.41859
wit_EKF_rpy:
- 0.20262557265127848
- 0.07169407065097404
- 126.80110476433603
whill_local_position_xyz:
- 4.56664472395121
- 0.17114681564819828
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.22058585276400985
whill_steering: 0.36
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.725925925925926
- 7.540740740740741
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001876620667609289
- -0.0005127453943932167
- 0.2526469283557232
wit_linear_acceleration_xyz:
- -0.012322364300699933
- 0.3039202348713692
- 9.847602154191451
wit_magnetic_field_xyz:
- -6.755014410983209
- -33.14821597098877
- -32.610396312819404
sim_true_position_xy:
- -129.97197634956908
- 85.82079388931388
sim_true_heading: 2.200329739626863
sim_true_latitude: 34.695773605012
sim_true_longitude: 137.41858147529558
sim_true_wheel_angular_velo:
- 6.757745871760751
- 7.571945440142373
sim_gnss_error_en:
- 0.7783973328948096
- -0.4909024467728133
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
