ublox_latitude: 34.695806
ublox_longitude: 137.4186296
wit_EKF_rpy:
- -0.01952423456327656
- 0.2598126635915724
- 113.16167134448969
whill_local_position_xyz:
- 0.44969423180425977
- 0.00042340124070572424
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0006234270672452286
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 5.014814814814815
- 5.103703703703704
sim_time: 1.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005713064667761131
- -0.002015394429269379
- -0.004718501691629892
wit_linear_acceleration_xyz:
- 0.49997097564864235
- -0.005601571786383182
- 9.807545227960558
wit_magnetic_field_xyz:
- 0.1576378698873418
- -36.110034931749524
- -31.546596216135562
sim_true_position_xy:
- -126.25679286271202
- 87.61423349238113
sim_true_heading: 1.9784945523799387
sim_true_latitude: 34.69578977205547
sim_true_longitude: 137.41862202284187
sim_true_wheel_angular_velo:
- 5.085834321152281
- 5.08315488818417
sim_gnss_error_en:
- 0.6985952202033026
- 1.8003481066898241
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
