ublox_latitude: 34.6948268
ublox_longitude: 137.4206748
wit_EKF_rpy:
- 0.17727697995152675
- 0.369259504752615
- -72.88426582606681
whill_local_position_xyz:
- 23.4102960570269
- 89.31180973403484
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11252887580903116
whill_steering: 0.0
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.088888888888889
- 8.074074074074074
sim_time: 95.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008657651032927587
- -0.0021863891722660265
- -0.005513706274027299
wit_linear_acceleration_xyz:
- -0.04078485883218254
- 0.025026713389057514
- 9.776248183599174
wit_magnetic_field_xyz:
- 15.287725049205248
- 21.891787490823347
- -31.61870748755708
sim_true_position_xy:
- 60.65000416029319
- -20.231354265100745
sim_true_heading: -1.2529264800550235
sim_true_latitude: 34.69481762695417
sim_true_longitude: 137.420661931459
sim_true_wheel_angular_velo:
- 8.065049642599009
- 8.052538912959244
sim_gnss_error_en:
- 1.177251482687053
- 1.0153412099646777
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.96
sim_perturbation: ''
