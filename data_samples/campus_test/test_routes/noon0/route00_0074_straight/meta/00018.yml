ublox_latitude: 34.6941356
ublox_longitude: 137.420702
wit_EKF_rpy:
- 0.1591423129321154
- -0.08489289900816771
- 16.477648485647425
whill_local_position_xyz:
- 9.929284499387975
- 14.567023322648744
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6102232084539234
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.244444444444445
sim_time: 23.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00322618204346014
- -0.0003486617402625647
- -0.0019139523923062181
wit_linear_acceleration_xyz:
- 0.003417026071193915
- 0.024470793553445155
- 9.805262094011985
wit_magnetic_field_xyz:
- 41.015614948520486
- -10.028596737104845
- -31.77034728279878
sim_true_position_xy:
- 64.00145035549723
- -95.75689487427316
sim_true_heading: 0.2699616419321371
sim_true_latitude: 34.694136817748735
sim_true_longitude: 137.42069850327448
sim_true_wheel_angular_velo:
- 8.276546105038237
- 8.261965391466989
sim_gnss_error_en:
- 0.3245122743847669
- -0.13342010474029548
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
