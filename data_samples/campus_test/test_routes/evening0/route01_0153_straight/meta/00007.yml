ublox_latitude: 34.694667
ublox_longitude: 137.4205419
wit_EKF_rpy:
- 0.1693076082379504
- 0.40978620650839115
- -165.25350097060272
whill_local_position_xyz:
- 39.034439195039646
- 8.527316792494053
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.51486628682799
whill_steering: 0.07
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.237037037037037
sim_time: 40.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008913524833836831
- -0.003067685477748232
- 0.04103209031707124
wit_linear_acceleration_xyz:
- -0.01464272092346715
- 0.08242952346684305
- 9.81482238173825
wit_magnetic_field_xyz:
- -23.140096859198884
- -4.1773074030407455
- -30.803046171658437
sim_true_position_xy:
- 48.81768619939391
- -36.107159374153255
sim_true_heading: -2.8879228088628928
sim_true_latitude: 34.694674518508336
sim_true_longitude: 137.42053279314774
sim_true_wheel_angular_velo:
- 8.123660241505139
- 8.263794162608379
sim_gnss_error_en:
- 0.8338060870597377
- -0.8364242892569206
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 1.0
sim_perturbation: ''
