ublox_latitude: 34.6947357
ublox_longitude: 137.4204965
wit_EKF_rpy:
- 0.20376650417812944
- 0.015563786043452262
- -2.114546687078569
whill_local_position_xyz:
- 7.125691989591744
- 83.13767307988199
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.2825373490921796
whill_steering: -0.27
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.622222222222222
- 7.792592592592593
sim_time: 78.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 5.147310894964207e-05
- -0.0022488807161873845
- -0.2604718946181565
wit_linear_acceleration_xyz:
- -0.0026761526216324497
- -0.28734566761353486
- 9.851798057637515
wit_magnetic_field_xyz:
- 41.933128410427315
- -0.884617833932928
- -32.4495857266166
sim_true_position_xy:
- 44.05548926474685
- -29.79581065129492
sim_true_heading: -0.026834488926114286
sim_true_latitude: 34.69473141103966
sim_true_longitude: 137.42048081915982
sim_true_wheel_angular_velo:
- 8.657928888954498
- 7.8129275399605795
sim_gnss_error_en:
- 1.4340505359283309
- 0.48055452847276914
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.27
- 1.0
sim_perturbation: ''
