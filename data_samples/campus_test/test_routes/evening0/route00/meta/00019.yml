ublox_latitude: 34.6957579
ublox_longitude: 137.4185864
wit_EKF_rpy:
- -0.06143753202929691
- -0.15327319301000464
- 118.98572309459543
whill_local_position_xyz:
- 4.0359932502783185
- 0.11556085577998733
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1139881949937535
whill_steering: 0.28
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.977777777777778
- 7.474074074074075
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012100850771392501
- -0.002567513189651276
- 0.15507264668712456
wit_linear_acceleration_xyz:
- 0.015133338460009162
- 0.15527375673581092
- 9.810533173539827
wit_magnetic_field_xyz:
- -3.4514953378924487
- -36.37605120013161
- -31.53295450603885
sim_true_position_xy:
- -129.49569084736262
- 86.09382982020782
sim_true_heading: 2.0915267277891543
sim_true_latitude: 34.69577606629648
sim_true_longitude: 137.41858667347236
sim_true_wheel_angular_velo:
- 6.977721129664548
- 7.478870094513908
sim_gnss_error_en:
- -0.027228868016172345
- -2.0206227624823887
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
