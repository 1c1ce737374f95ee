ublox_latitude: 34.6939643
ublox_longitude: 137.4206369
wit_EKF_rpy:
- 0.10589922565069534
- -0.07907628935558883
- 101.4587604628853
whill_local_position_xyz:
- 55.2995576468964
- 86.19594970590623
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.15331767322856196
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.170370370370371
sim_time: 116.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00047208096359118855
- -0.0017621894121591106
- -0.042036056281489056
wit_linear_acceleration_xyz:
- -0.00870147981706225
- -0.03311551693051877
- 9.796611182951356
wit_magnetic_field_xyz:
- 7.00589376996331
- -35.22157919741806
- -31.233601747461165
sim_true_position_xy:
- 58.58314176909598
- -115.1685244779866
sim_true_heading: 1.755776324652465
sim_true_latitude: 34.69396183603428
sim_true_longitude: 137.4206393672331
sim_true_wheel_angular_velo:
- 8.273917929502781
- 8.144644776815248
sim_gnss_error_en:
- -0.226073691071703
- 0.27777938073856323
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
