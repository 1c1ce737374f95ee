ublox_latitude: 34.6957785
ublox_longitude: 137.4186292
wit_EKF_rpy:
- 0.23335384772989728
- -0.22820188766045388
- 114.02478468168576
whill_local_position_xyz:
- 0.6577770928567127
- -0.0008845696756121318
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0004119145936509017
whill_steering: 0.02
whill_throttle: 0.88
whill_LR_wheel_angular_velo:
- 5.777777777777778
- 5.822222222222223
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0010945756291825704
- -0.002699096108078783
- 0.008428274862172885
wit_linear_acceleration_xyz:
- 0.36138161121797624
- 0.04625105057564593
- 9.83180844085037
wit_magnetic_field_xyz:
- -0.6571527550696064
- -34.99342421630777
- -32.55773898953705
sim_true_position_xy:
- -126.44588251511783
- 87.53385319608904
sim_true_heading: 1.9779413585190238
sim_true_latitude: 34.695789047461105
sim_true_longitude: 137.4186199591137
sim_true_wheel_angular_velo:
- 5.808942058000635
- 5.8358796589574045
sim_gnss_error_en:
- 0.8492406039640251
- -1.1697278478087976
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
