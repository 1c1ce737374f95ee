ublox_latitude: 34.6948253
ublox_longitude: 137.4206452
wit_EKF_rpy:
- 0.09631919640449972
- -0.12688434535991075
- -70.65868213949406
whill_local_position_xyz:
- 23.39379076296444
- 88.27215034855173
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09937123219301593
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.25925925925926
sim_time: 94.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -1.8420483877558576e-05
- 0.0015573268490017558
- -0.0074581830413174045
wit_linear_acceleration_xyz:
- -0.0005183638102268275
- 0.011057590509465849
- 9.800544681930312
wit_magnetic_field_xyz:
- 16.666112645374508
- 22.272202248006735
- -30.767309941493362
sim_true_position_xy:
- 59.812184003134796
- -20.515847368038575
sim_true_heading: -1.2324297674724272
sim_true_latitude: 34.694815062500766
sim_true_longitude: 137.4206527875068
sim_true_wheel_angular_velo:
- 8.254665797029535
- 8.239505933615927
sim_gnss_error_en:
- -0.6913737902600708
- 1.1302271395556032
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
