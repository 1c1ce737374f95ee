ublox_latitude: 34.6946581
ublox_longitude: 137.4205362
wit_EKF_rpy:
- 0.14618846063463192
- 0.2528003036217883
- -160.3012096772597
whill_local_position_xyz:
- 38.98413514890391
- 9.22850360080316
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.566443537636982
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.333333333333334
sim_time: 42.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004225702211531737
- -0.0013508723876697237
- 0.05947278154955516
wit_linear_acceleration_xyz:
- 0.0014030285919143133
- 0.09720799422488657
- 9.755001902004997
wit_magnetic_field_xyz:
- -22.704316657631622
- -1.4363133386559999
- -31.491138810871803
sim_true_position_xy:
- 49.10125589743489
- -37.04135523403693
sim_true_heading: -2.824178792637747
sim_true_latitude: 34.69466609738417
sim_true_longitude: 137.42053588795523
sim_true_wheel_angular_velo:
- 8.196348443187137
- 8.383180944422765
sim_gnss_error_en:
- 0.029621444230519156
- -0.881846082722905
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
