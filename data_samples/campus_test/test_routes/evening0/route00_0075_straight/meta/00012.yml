ublox_latitude: 34.6941175
ublox_longitude: 137.4207176
wit_EKF_rpy:
- 0.13234677063920178
- -0.14257369185091953
- 18.283338378242732
whill_local_position_xyz:
- 10.062843570647367
- 13.283724905199204
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6064739900182203
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.200000000000001
sim_time: 21.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0017404475465353328
- -0.0010183304716775306
- -0.023311793529090956
wit_linear_acceleration_xyz:
- 0.013305893770168477
- -0.007040262773548404
- 9.812362225773922
wit_magnetic_field_xyz:
- 41.44655967971262
- -10.993146595461598
- -31.95302397141149
sim_true_position_xy:
- 64.39155970018311
- -97.00479272147766
sim_true_heading: 0.2696255393487621
sim_true_latitude: 34.69412556881258
sim_true_longitude: 137.4207027607806
sim_true_wheel_angular_velo:
- 8.289326673510658
- 8.209871840384084
sim_gnss_error_en:
- 1.3557854049801499
- -0.8948339201157922
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
