ublox_latitude: 34.6944863
ublox_longitude: 137.4205629
wit_EKF_rpy:
- 0.17510070798295704
- -0.1792466759545065
- 17.311926713903027
whill_local_position_xyz:
- 7.6045695331228504
- 56.55865431939297
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.648505652928124
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.303703703703704
sim_time: 56.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012656904518453047
- 0.0023660655420608724
- 0.01840698381065667
wit_linear_acceleration_xyz:
- 0.030837720576096298
- 0.05368323422228598
- 9.857126857365193
wit_magnetic_field_xyz:
- 41.34934510517005
- -10.562006705307505
- -32.43704753723213
sim_true_position_xy:
- 51.73747739664928
- -55.60986387757051
sim_true_heading: 0.3184758208755709
sim_true_latitude: 34.69449871536591
sim_true_longitude: 137.42056465837072
sim_true_wheel_angular_velo:
- 8.196514134325412
- 8.256524466389186
sim_gnss_error_en:
- -0.1654596117722637
- -1.3720584504060607
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
