ublox_latitude: 34.694101
ublox_longitude: 137.4207206
wit_EKF_rpy:
- 0.054735455949494166
- -0.46000251894320593
- 21.96045705204961
whill_local_position_xyz:
- 10.210112452836562
- 11.124445276949757
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6725899859566289
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.192592592592593
sim_time: 20.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014762115720453677
- -0.00032292423729373266
- -0.021705825114264256
wit_linear_acceleration_xyz:
- 0.03470693727676387
- -0.018145713014280185
- 9.858512549903274
wit_magnetic_field_xyz:
- 41.11249498945065
- -13.403164006349291
- -31.104369559887726
sim_true_position_xy:
- 65.03523226254991
- -99.07141791347361
sim_true_heading: 0.335459465427304
sim_true_latitude: 34.69410693961536
sim_true_longitude: 137.42070978557695
sim_true_wheel_angular_velo:
- 8.284545653709944
- 8.200643214831144
sim_gnss_error_en:
- 0.9882124496679059
- -0.6607624023290294
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
