ublox_latitude: 34.6957748
ublox_longitude: 137.4186115
wit_EKF_rpy:
- 0.14837069775450015
- -0.08068384661971696
- 114.60416770227783
whill_local_position_xyz:
- 1.9011548222356403
- 0.010405490204207613
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.011988796667024295
whill_steering: 0.01
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.037037037037037
- 7.051851851851852
sim_time: 2.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0023437435039125242
- -0.000877199953385441
- 0.007690639525820908
wit_linear_acceleration_xyz:
- 0.04714652289003829
- 0.03230468243810535
- 9.80907975529564
wit_magnetic_field_xyz:
- -1.4073892841031466
- -35.888667297813086
- -31.903121754274768
sim_true_position_xy:
- -127.57933025274613
- 87.03329204396464
sim_true_heading: 1.9895678909979315
sim_true_latitude: 34.6957845351188
sim_true_longitude: 137.4186075886463
sim_true_wheel_angular_velo:
- 7.046078128883158
- 7.064340889952417
sim_gnss_error_en:
- 0.36273759602325256
- -1.0768973216715578
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
