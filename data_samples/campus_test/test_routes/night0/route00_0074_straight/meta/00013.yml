ublox_latitude: 34.6941264
ublox_longitude: 137.4207039
wit_EKF_rpy:
- -0.12077461970545315
- -0.0907223488702851
- 16.967301771907824
whill_local_position_xyz:
- 10.040096255962752
- 13.265908957348357
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6173344075230551
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.303703703703704
- 8.303703703703704
sim_time: 21.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005299092055479744
- 0.0033855972309205567
- -0.03562224965718498
wit_linear_acceleration_xyz:
- -0.006596428387894902
- -0.06390913766343756
- 9.8684537179177
wit_magnetic_field_xyz:
- 41.215901502065904
- -9.632820752272744
- -31.458312431644245
sim_true_position_xy:
- 64.37030120273765
- -97.05512269899934
sim_true_heading: 0.27837029978323047
sim_true_latitude: 34.69412511512497
sim_true_longitude: 137.42070252876442
sim_true_wheel_angular_velo:
- 8.345370288415523
- 8.232610066305082
sim_gnss_error_en:
- 0.12536593069688273
- 0.13879865176529965
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
