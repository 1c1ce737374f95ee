ublox_latitude: 34.6942687
ublox_longitude: 137.4206765
wit_EKF_rpy:
- 0.03521919104381733
- 0.05346093171178432
- -163.80140511504683
whill_local_position_xyz:
- 39.50917723598301
- 54.19864978768868
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5655691184922893
whill_steering: 0.0
whill_throttle: 0.95
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.081481481481482
sim_time: 77.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0021642762793050293
- -0.0003195195759654318
- -0.0011279641807356263
wit_linear_acceleration_xyz:
- -0.03140015771886209
- 0.00605398433978065
- 9.836280435272005
wit_magnetic_field_xyz:
- -22.117939615883355
- -3.487963327295962
- -30.816137024732313
sim_true_position_xy:
- 62.28419189257982
- -79.94214311658308
sim_true_heading: -2.840972082728196
sim_true_latitude: 34.69427937659364
sim_true_longitude: 137.42067976251064
sim_true_wheel_angular_velo:
- 8.106270124000218
- 8.102666839051846
sim_gnss_error_en:
- -0.3015415114887811
- -1.180679065101461
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.95
sim_perturbation: ''
