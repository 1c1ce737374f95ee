ublox_latitude: 34.6957713
ublox_longitude: 137.4185869
wit_EKF_rpy:
- 0.09499176102279683
- 0.0649484002619195
- 116.25808938699315
whill_local_position_xyz:
- 3.7343273962405656
- 0.03929484755349845
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.04910853359340197
whill_steering: 0.23
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.007407407407408
- 7.251851851851852
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0002906974057188887
- -0.0027181932375591454
- 0.11216456298826984
wit_linear_acceleration_xyz:
- -0.011090101695861124
- 0.13467202167080375
- 9.783379937559637
wit_magnetic_field_xyz:
- -1.3368726865560776
- -35.134226114678086
- -32.48193396145346
sim_true_position_xy:
- -129.2483913201436
- 86.28200402575588
sim_true_heading: 2.0272251424277856
sim_true_latitude: 34.69577776258393
sim_true_longitude: 137.41858937249077
sim_true_wheel_angular_velo:
- 6.9517410559113175
- 7.3158318093547
sim_gnss_error_en:
- -0.22547244096062138
- -0.7140695159973408
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
