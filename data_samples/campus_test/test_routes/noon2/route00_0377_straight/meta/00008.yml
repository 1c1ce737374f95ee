ublox_latitude: 34.6948295
ublox_longitude: 137.4206883
wit_EKF_rpy:
- 0.1456525251311739
- -0.04254593408728814
- -73.25163096320631
whill_local_position_xyz:
- 24.60788916632074
- 89.44494998397462
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10791596908155902
whill_steering: -0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.022222222222222
- 8.0
sim_time: 96.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012069736667136687
- -0.0035120036767772424
- -0.010662150159352754
wit_linear_acceleration_xyz:
- -0.026054178115806223
- 0.013535455218099235
- 9.802662864623912
wit_magnetic_field_xyz:
- 14.873655725263372
- 22.09437910137699
- -31.985268602839028
sim_true_position_xy:
- 61.79474548961347
- -19.857344224561288
sim_true_heading: -1.258048213468143
sim_true_latitude: 34.694820998319834
sim_true_longitude: 137.42067442514247
sim_true_wheel_angular_velo:
- 8.023702213710493
- 7.998507395607371
sim_gnss_error_en:
- 1.2694425333473365
- 0.9471099778229873
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.97
sim_perturbation: ''
