ublox_latitude: 34.6945316
ublox_longitude: 137.420565
wit_EKF_rpy:
- 0.23571515864354214
- 0.8896861312503882
- 16.282917018916987
whill_local_position_xyz:
- 7.805169572777691
- 60.69280234359548
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.60970988128363
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.281481481481482
sim_time: 60.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013836342982866492
- -0.0012569825787092366
- 0.015561551708213495
wit_linear_acceleration_xyz:
- -0.04120076964918787
- 0.05794510774044269
- 9.808012486826483
wit_magnetic_field_xyz:
- 41.483829352898404
- -9.993793294541364
- -32.51922716926526
sim_true_position_xy:
- 50.46207113335378
- -51.398379778966394
sim_true_heading: 0.2936792723950683
sim_true_latitude: 34.694536678961434
sim_true_longitude: 137.42055073894807
sim_true_wheel_angular_velo:
- 8.247052245920358
- 8.292644169880138
sim_gnss_error_en:
- 1.3090495932351818
- -0.5624984764370778
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
