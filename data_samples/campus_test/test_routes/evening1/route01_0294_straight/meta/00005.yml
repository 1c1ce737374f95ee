ublox_latitude: 34.6942989
ublox_longitude: 137.4206686
wit_EKF_rpy:
- -0.03869658546839606
- -0.13371045960786526
- -163.84692980052463
whill_local_position_xyz:
- 39.77295977721631
- 51.42791744480152
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5444334905773331
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.451851851851853
- 8.200000000000001
sim_time: 74.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012990573460950157
- 0.003482301462446251
- -0.018747556713007568
wit_linear_acceleration_xyz:
- 0.02291748267762846
- -0.03020367965870062
- 9.82026653080471
wit_magnetic_field_xyz:
- -23.09642588807495
- -3.3551415434988896
- -31.476813413808927
sim_true_position_xy:
- 61.35916575162786
- -76.90003321934984
sim_true_heading: -2.8557708570724487
sim_true_latitude: 34.694306799106194
sim_true_longitude: 137.42066966710263
sim_true_wheel_angular_velo:
- 8.30921919043044
- 8.251209368651349
sim_gnss_error_en:
- -0.09396506758395874
- -0.872356816015174
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
