ublox_latitude: 34.6947552
ublox_longitude: 137.4205517
wit_EKF_rpy:
- 0.08503710910081295
- 0.11540035817404842
- 108.5521113725404
whill_local_position_xyz:
- 35.47797384672725
- 0.0901874987939491
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.012193724850819664
whill_steering: 0.17
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.622222222222223
- 6.8
sim_time: 30.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019205961808923498
- -0.002606975331414211
- 0.06381190720430184
wit_linear_acceleration_xyz:
- -0.008704264838719052
- 0.08114747533203474
- 9.838224453351494
wit_magnetic_field_xyz:
- 2.7059858696752337
- -35.89890189803622
- -32.27526557464546
sim_true_position_xy:
- 49.6343865144782
- -26.99320983792498
sim_true_heading: 1.8925754746578622
sim_true_latitude: 34.694756674235
sim_true_longitude: 137.42054170709878
sim_true_wheel_angular_velo:
- 6.596567763560737
- 6.81769914417778
sim_gnss_error_en:
- 0.9132810619825243
- -0.1660670919112146
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.17
- 0.79
sim_perturbation: ''
