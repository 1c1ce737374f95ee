ublox_latitude: 34.6957899
ublox_longitude: 137.4186119
wit_EKF_rpy:
- -0.027579629125580825
- -0.05681551723890834
- 113.13614885449242
whill_local_position_xyz:
- 1.1319382747634426
- -0.007417231833157994
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.012433302553092324
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.57037037037037
- 6.622222222222223
sim_time: 2.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008103330423400974
- 0.0029818080184593173
- -0.005775228018700543
wit_linear_acceleration_xyz:
- 0.1430783721756506
- -0.008592098894623049
- 9.827409417269305
wit_magnetic_field_xyz:
- -0.22737322609313199
- -34.98631837637607
- -32.942243921490096
sim_true_position_xy:
- -126.87850525091628
- 87.35396366922252
sim_true_heading: 1.9660791799102153
sim_true_latitude: 34.695787425831824
sim_true_longitude: 137.41861523746013
sim_true_wheel_angular_velo:
- 6.597066641388407
- 6.580602528258833
sim_gnss_error_en:
- -0.3026091541365206
- 0.27918976893571446
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
