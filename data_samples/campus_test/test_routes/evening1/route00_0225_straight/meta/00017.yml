ublox_latitude: 34.6945055
ublox_longitude: 137.4205605
wit_EKF_rpy:
- -0.13646135301804035
- -0.10682660931965511
- 20.171012746994943
whill_local_position_xyz:
- 7.137460134213192
- 58.085007888244036
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6523915525452175
whill_steering: -0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.02962962962963
sim_time: 60.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0027988761010494106
- 0.0020171544624468735
- -0.027649929463057984
wit_linear_acceleration_xyz:
- -0.003964222940783977
- -0.05905995913421047
- 9.792523872535142
wit_magnetic_field_xyz:
- 41.079365428203914
- -11.926770255375585
- -33.035696416229165
sim_true_position_xy:
- 51.140409772828605
- -53.91759342624473
sim_true_heading: 0.31543419962637653
sim_true_latitude: 34.69451397000967
sim_true_longitude: 137.42055814212847
sim_true_wheel_angular_velo:
- 8.179961916338055
- 8.082860895064147
sim_gnss_error_en:
- 0.219193507225404
- -0.937624321716344
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.98
sim_perturbation: ''
