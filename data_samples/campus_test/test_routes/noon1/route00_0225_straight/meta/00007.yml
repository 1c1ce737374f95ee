ublox_latitude: 34.6945063
ublox_longitude: 137.4205738
wit_EKF_rpy:
- 0.19673892359173703
- 0.14541702569144685
- 16.956162044823763
whill_local_position_xyz:
- 7.927411235795375
- 57.59413123058812
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.622201586120049
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.251851851851852
sim_time: 58.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015241244548151421
- -0.0003898133003285442
- -0.003360168619332386
wit_linear_acceleration_xyz:
- -0.03610075556392718
- 0.027978990692040497
- 9.846093582966912
wit_magnetic_field_xyz:
- 41.1786402512784
- -10.55280234225704
- -32.02284055153649
sim_true_position_xy:
- 51.362667748698186
- -54.376245975223824
sim_true_heading: 0.3049681547413585
sim_true_latitude: 34.69450983557224
sim_true_longitude: 137.42056056780547
sim_true_wheel_angular_velo:
- 8.296572324888723
- 8.281956876334938
sim_gnss_error_en:
- 1.2094478291586734
- -0.38922538821965824
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
