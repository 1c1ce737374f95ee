ublox_latitude: 34.695795
ublox_longitude: 137.4185941
wit_EKF_rpy:
- 0.15097315839350497
- 0.30492142084385715
- 116.31874313360134
whill_local_position_xyz:
- 3.5148674027079476
- 0.017635215351131408
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.02882871046805615
whill_steering: 0.18
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.111111111111112
- 7.348148148148148
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007894196934821848
- -0.002068096359087213
- 0.06026853489986069
wit_linear_acceleration_xyz:
- -0.029948418629472447
- 0.09358545256983318
- 9.802915551061592
wit_magnetic_field_xyz:
- -1.828871522104304
- -35.879159458808644
- -32.94426990327241
sim_true_position_xy:
- -129.0527379040123
- 86.39098217114768
sim_true_heading: 2.0062197803571618
sim_true_latitude: 34.69577874496885
sim_true_longitude: 137.41859150785154
sim_true_wheel_angular_velo:
- 7.111634974639925
- 7.321087659126624
sim_gnss_error_en:
- 0.23826311007432766
- 1.7981900149121666
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
