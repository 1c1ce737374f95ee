ublox_latitude: 34.6942774
ublox_longitude: 137.420675
wit_EKF_rpy:
- -0.16036482965052917
- -0.18439430596323722
- -164.25348681442316
whill_local_position_xyz:
- 39.41061708558379
- 53.6990511674832
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5490207629441912
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.311111111111112
sim_time: 78.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0034209949076381076
- 0.0009075449388869528
- 0.0074777716626478665
wit_linear_acceleration_xyz:
- 0.009335643898615496
- -0.02135870177038343
- 9.805721521369778
wit_magnetic_field_xyz:
- -22.462557848124195
- -3.3916072339541516
- -31.007510429452065
sim_true_position_xy:
- 62.008271904826
- -79.14212969855744
sim_true_heading: -2.8624052177648034
sim_true_latitude: 34.69428658816227
sim_true_longitude: 137.42067675121035
sim_true_wheel_angular_velo:
- 8.225443101472978
- 8.242816536719683
sim_gnss_error_en:
- -0.15920340902932992
- -1.0191289377546098
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
