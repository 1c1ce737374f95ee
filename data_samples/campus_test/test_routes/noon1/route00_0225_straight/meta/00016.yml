ublox_latitude: 34.6945347
ublox_longitude: 137.4205662
wit_EKF_rpy:
- 0.34520625809167327
- -0.13172471053867124
- 16.114452461735993
whill_local_position_xyz:
- 7.8167070666487115
- 60.383628774964485
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6065710571058522
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.266666666666667
sim_time: 60.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007431797091409521
- -0.0005619141475013916
- 0.011690902436986469
wit_linear_acceleration_xyz:
- -0.02184819707398997
- 0.07201605192781811
- 9.828405182457944
wit_magnetic_field_xyz:
- 41.39611623493127
- -10.57826006797874
- -32.315209005136
sim_true_position_xy:
- 50.551398841363394
- -51.69554226816001
sim_true_heading: 0.2904633490574797
sim_true_latitude: 34.69453400024867
sim_true_longitude: 137.42055171384567
sim_true_wheel_angular_velo:
- 8.262069258764473
- 8.298146107191393
sim_gnss_error_en:
- 1.3246179859983995
- 0.07937431158639033
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
