ublox_latitude: 34.6947205
ublox_longitude: 137.4204986
wit_EKF_rpy:
- 0.30208371333334016
- -0.019506589541283682
- 14.911088803152133
whill_local_position_xyz:
- 6.907630766083117
- 81.30966257840393
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5802678971830295
whill_steering: -0.21
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.407407407407408
- 8.096296296296297
sim_time: 77.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020043583876683153
- 0.0010419430983190268
- -0.09707029357753184
wit_linear_acceleration_xyz:
- -0.029981090372508064
- -0.06993950640549845
- 9.846246889544915
wit_magnetic_field_xyz:
- 41.76472935941107
- -9.445846414917705
- -32.46546839875291
sim_true_position_xy:
- 44.3177395890022
- -31.624747146554135
sim_true_heading: 0.2700032115207831
sim_true_latitude: 34.69471492446806
sim_true_longitude: 137.42048368124938
sim_true_wheel_angular_velo:
- 8.44889936861367
- 8.127430283902983
sim_gnss_error_en:
- 1.3703662709272924
- 0.6214173658465165
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.21
- 0.99
sim_perturbation: ''
