ublox_latitude: 34.6948393
ublox_longitude: 137.4206913
wit_EKF_rpy:
- 0.10895696071618066
- 0.30503147559317395
- -72.81133532965876
whill_local_position_xyz:
- 27.403930646832876
- 88.55573956085536
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06098893000778194
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 8.311111111111112
sim_time: 98.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001520994495535651
- -0.0019725323790491956
- 0.010097931244289138
wit_linear_acceleration_xyz:
- -0.018958415086104782
- 0.03495810063265502
- 9.822142972513367
wit_magnetic_field_xyz:
- 15.582288283464862
- 22.088851779495148
- -30.965534240355012
sim_true_position_xy:
- 63.658863677556475
- -19.28458294444943
sim_true_heading: -1.2705846385600832
sim_true_latitude: 34.69482616124059
sim_true_longitude: 137.42069477008982
sim_true_wheel_angular_velo:
- 8.239988062501894
- 8.281654178222448
sim_gnss_error_en:
- -0.3177489493260305
- 1.453587036958186
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
