ublox_latitude: 34.6939654
ublox_longitude: 137.4206727
wit_EKF_rpy:
- 0.02382936589155926
- 0.015689635065223192
- 106.4193949953528
whill_local_position_xyz:
- 51.1049795627889
- 87.06536477618106
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.024280956083072028
whill_steering: -0.08
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.414814814814815
- 8.192592592592593
sim_time: 112.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003562643742737549
- -0.003744723444197596
- -0.046119152688658134
wit_linear_acceleration_xyz:
- 0.019544501449463576
- -0.053270687318854065
- 9.778562806060181
wit_magnetic_field_xyz:
- 4.5211327767640395
- -35.65171321515708
- -32.227374129859356
sim_true_position_xy:
- 61.050237296892334
- -114.53523654057645
sim_true_heading: 1.8476301601417884
sim_true_latitude: 34.69396754453062
sim_true_longitude: 137.42066629277303
sim_true_wheel_angular_velo:
- 8.371067899318193
- 8.218574290687624
sim_gnss_error_en:
- 0.5865398183743581
- -0.23364513755551514
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.08
- 1.0
sim_perturbation: ''
