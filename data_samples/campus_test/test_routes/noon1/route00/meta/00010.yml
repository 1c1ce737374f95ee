ublox_latitude: 34.6957765
ublox_longitude: 137.4186207
wit_EKF_rpy:
- 0.29827456447532325
- -0.14482971748839985
- 114.8974901524542
whill_local_position_xyz:
- 1.6446147745883948
- 0.004811875021238604
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.012055184194622873
whill_steering: -0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.940740740740741
- 6.985185185185186
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001527990260423453
- -0.0016717907364836278
- 0.013691335142076076
wit_linear_acceleration_xyz:
- 0.06931077154811227
- 0.06483407967864402
- 9.837161042553827
wit_magnetic_field_xyz:
- -0.5168134187325604
- -35.344490657792164
- -32.88456869158887
sim_true_position_xy:
- -127.34848918358209
- 87.13781508204629
sim_true_heading: 1.99069710375273
sim_true_latitude: 34.69578547734816
sim_true_longitude: 137.41861010804905
sim_true_wheel_angular_velo:
- 6.969045526604254
- 7.007952486314585
sim_gnss_error_en:
- 0.9713777531847337
- -0.996816542163862
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
