ublox_latitude: 34.6957807
ublox_longitude: 137.4186223
wit_EKF_rpy:
- 0.14684224182535502
- 0.24362473717405164
- 113.60330960372683
whill_local_position_xyz:
- 0.057194416975826626
- 4.985656990176095e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0016518701361568815
whill_steering: 0.01
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.511111111111111
- 1.511111111111111
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001657212614719914
- -0.0016361659567721537
- 0.007747394565601204
wit_linear_acceleration_xyz:
- 0.4583077137722684
- 0.02667456421888285
- 9.805120059650818
wit_magnetic_field_xyz:
- 0.2992821807712934
- -35.33109158904311
- -32.390831381839526
sim_true_position_xy:
- -125.90666335855451
- 87.76559184543827
sim_true_heading: 1.979599747949461
sim_true_latitude: 34.69579113648615
sim_true_longitude: 137.41862584416185
sim_true_wheel_angular_velo:
- 1.501222173490243
- 1.5193150308180159
sim_gnss_error_en:
- -0.32251649839826185
- -1.1529726479815756
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
