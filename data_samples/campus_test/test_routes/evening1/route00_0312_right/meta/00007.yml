ublox_latitude: 34.6947052
ublox_longitude: 137.4204849
wit_EKF_rpy:
- -0.07537462269696171
- 0.22645324022611205
- 14.832538369114774
whill_local_position_xyz:
- 5.683535766972404
- 81.80958210100066
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.567862838221906
whill_steering: -0.23
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.481481481481481
- 8.051851851851852
sim_time: 79.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003803788599390617
- 0.004018919678914625
- -0.12665430602476319
wit_linear_acceleration_xyz:
- -0.016593992580374133
- -0.1726554201376258
- 9.820975746231573
wit_magnetic_field_xyz:
- 41.449462658716776
- -9.142204600881922
- -32.96389424136441
sim_true_position_xy:
- 44.23808199548748
- -31.098851678458274
sim_true_heading: 0.2286913122503691
sim_true_latitude: 34.69471966504471
sim_true_longitude: 137.42048281189852
sim_true_wheel_angular_velo:
- 8.501107061731592
- 8.07996810646302
sim_gnss_error_en:
- 0.18789370590717647
- -1.6059163741766485
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.23
- 1.0
sim_perturbation: ''
