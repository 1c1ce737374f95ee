ublox_latitude: 34.6957648
ublox_longitude: 137.4185781
wit_EKF_rpy:
- 0.0848749351239857
- 0.3893398827777007
- 127.54388273144319
whill_local_position_xyz:
- 4.7999941089176605
- 0.18275227069323094
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.2456703452230145
whill_steering: 0.39
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.8
- 7.592592592592593
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -2.516380051058618e-05
- -0.0022722586262484187
- 0.2760773576950114
wit_linear_acceleration_xyz:
- -0.03321781379651019
- 0.3111343685022649
- 9.793594610810025
wit_magnetic_field_xyz:
- -7.262533369478443
- -32.5022634911164
- -31.914027608072992
sim_true_position_xy:
- -130.17000385530918
- 85.72810830676623
sim_true_heading: 2.2238581486029094
sim_true_latitude: 34.69577276949242
sim_true_longitude: 137.4185793140216
sim_true_wheel_angular_velo:
- 6.7365759161932255
- 7.6252906367026
sim_gnss_error_en:
- -0.11393166466160087
- -0.880580526625271
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
