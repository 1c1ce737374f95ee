ublox_latitude: 34.6944928
ublox_longitude: 137.4205606
wit_EKF_rpy:
- 0.006206848770798707
- 0.05595577084266266
- 17.74186064172962
whill_local_position_xyz:
- 7.5280122321823795
- 57.48532844545795
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6558919354427992
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.333333333333334
sim_time: 57.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020860859567210684
- 0.0025203465210990126
- 0.0015991650195246413
wit_linear_acceleration_xyz:
- 0.0015062939163791988
- 0.0038826796026699413
- 9.834826717202914
wit_magnetic_field_xyz:
- 41.38867814017294
- -11.61898342163319
- -32.506894681125985
sim_true_position_xy:
- 51.44249260630773
- -54.72933720414718
sim_true_heading: 0.32604858035680495
sim_true_latitude: 34.694506652702096
sim_true_longitude: 137.42056143898571
sim_true_wheel_angular_velo:
- 8.287245008794548
- 8.293533956958404
sim_gnss_error_en:
- -0.07981080208967933
- -1.536301382264912
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
