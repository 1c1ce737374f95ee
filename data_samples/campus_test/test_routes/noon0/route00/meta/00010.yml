ublox_latitude: 34.6957767
ublox_longitude: 137.4186178
wit_EKF_rpy:
- 0.21767416255210142
- 0.23280240979327316
- 114.4872546984305
whill_local_position_xyz:
- 1.6383378805790971
- 0.007473284148845393
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.010153919571011106
whill_steering: 0.0
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.9185185185185185
- 6.977777777777778
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014541465095269878
- -7.180000156577042e-05
- 0.009785983614247262
wit_linear_acceleration_xyz:
- 0.08240177853762702
- 0.04639148184551263
- 9.800217887732442
wit_magnetic_field_xyz:
- -1.1995835766391318
- -36.00725172077716
- -31.88938165027898
sim_true_position_xy:
- -127.33913926302326
- 87.13996468644905
sim_true_heading: 1.9877978979935742
sim_true_latitude: 34.69578549672649
sim_true_longitude: 137.41861021009458
sim_true_wheel_angular_velo:
- 6.940671566989372
- 6.968374290748535
sim_gnss_error_en:
- 0.6999151303163986
- -0.97374422188624
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
