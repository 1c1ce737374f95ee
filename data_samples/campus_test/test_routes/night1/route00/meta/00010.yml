ublox_latitude: 34.6957903
ublox_longitude: 137.418612
wit_EKF_rpy:
- -0.07736122409613606
- 0.06987909019604407
- 113.08494152145067
whill_local_position_xyz:
- 1.6417837492350273
- -0.014069680006280012
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.01333026138155083
whill_steering: 0.0
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.896296296296296
- 6.955555555555556
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001939621618157585
- 0.002246206359225355
- -0.0019335636264410797
wit_linear_acceleration_xyz:
- 0.05468222252938879
- -0.013507610947797623
- 9.82636008251094
wit_magnetic_field_xyz:
- 0.28937859544160555
- -35.45482591073454
- -32.82647301402139
sim_true_position_xy:
- -127.34751925111868
- 87.15854679255199
sim_true_heading: 1.9654859180565296
sim_true_latitude: 34.69578566422985
sim_true_longitude: 137.41861011863182
sim_true_wheel_angular_velo:
- 6.915525237368054
- 6.915558520791471
sim_gnss_error_en:
- 0.16796985375136747
- 0.5128349362477378
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
