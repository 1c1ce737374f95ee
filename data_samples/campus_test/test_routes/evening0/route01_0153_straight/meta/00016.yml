ublox_latitude: 34.694644
ublox_longitude: 137.4205595
wit_EKF_rpy:
- 0.1252232326009537
- -0.22775296142644372
- -160.15071529598967
whill_local_position_xyz:
- 39.041689590973704
- 11.297889185282248
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.602541567633723
whill_steering: -0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.05925925925926
sim_time: 42.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.003374138102193138
- -0.002062162313140616
- -0.0033071076517435967
wit_linear_acceleration_xyz:
- -0.01649793278878118
- 0.02042380956848582
- 9.825645282578972
wit_magnetic_field_xyz:
- -22.38078260098351
- -1.2632591384820593
- -31.338210452653982
sim_true_position_xy:
- 49.655254321353965
- -38.748669045892015
sim_true_heading: -2.800400572901817
sim_true_latitude: 34.69465070713889
sim_true_longitude: 137.42054193415817
sim_true_wheel_angular_velo:
- 8.123964504920991
- 8.117313167565129
sim_gnss_error_en:
- 1.6112878722663992
- -0.7388324287063913
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.98
sim_perturbation: ''
