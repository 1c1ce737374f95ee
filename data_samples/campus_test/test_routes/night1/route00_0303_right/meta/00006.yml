ublox_latitude: 34.6947083
ublox_longitude: 137.4204814
wit_EKF_rpy:
- 0.04133090513665855
- -0.24049042870576
- 12.535776992370538
whill_local_position_xyz:
- 6.203245732198516
- 81.93767769625549
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5591521302313558
whill_steering: -0.19
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.37037037037037
- 8.148148148148149
sim_time: 77.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002278446975506482
- 0.003817935565946325
- -0.08844308728373115
wit_linear_acceleration_xyz:
- 0.04131164482319402
- -0.10142452104150945
- 9.842256050250672
wit_magnetic_field_xyz:
- 41.66015083966702
- -8.269775687346607
- -32.54346179015361
sim_true_position_xy:
- 44.286443095714546
- -31.345705310979096
sim_true_heading: 0.23258825761937185
sim_true_latitude: 34.69471743983287
sim_true_longitude: 137.42048333969586
sim_true_wheel_angular_velo:
- 8.406405426243289
- 8.111149429006788
sim_gnss_error_en:
- -0.17580055765037572
- -1.0089489594132837
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.19
- 1.0
sim_perturbation: ''
