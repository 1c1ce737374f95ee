ublox_latitude: 34.6941099
ublox_longitude: 137.4207149
wit_EKF_rpy:
- 0.15816491340636676
- 0.21290413979532674
- 19.498539856158942
whill_local_position_xyz:
- 10.107227171556803
- 11.785383813490817
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6644947383978632
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.14074074074074
sim_time: 20.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002446871656098335
- -0.001329594598875688
- -0.012085591132444881
wit_linear_acceleration_xyz:
- -0.0031356870050432816
- 0.012004657175369941
- 9.814291876944306
wit_magnetic_field_xyz:
- 39.85122192746528
- -11.797747925203685
- -31.41146315887811
sim_true_position_xy:
- 64.81160393285087
- -98.42825953962357
sim_true_heading: 0.32438856796333626
sim_true_latitude: 34.69411273724494
sim_true_longitude: 137.42070734497747
sim_true_wheel_angular_velo:
- 8.199070979597776
- 8.16087999386012
sim_gnss_error_en:
- 0.6912000036936857
- -0.3099231068326942
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
