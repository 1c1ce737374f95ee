ublox_latitude: 34.6957948
ublox_longitude: 137.4186214
wit_EKF_rpy:
- 0.0028609734893873654
- -0.11790385033875102
- 113.57929067808611
whill_local_position_xyz:
- 0.0
- 0.0
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0
whill_steering: 0.0
whill_throttle: 0.2
whill_LR_wheel_angular_velo:
- -0.014814814814814815
- 0.007407407407407408
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020982299780635053
- 0.001295646052949836
- -0.0011491023356642288
wit_linear_acceleration_xyz:
- 0.020228769860136685
- 0.0004908566803517493
- 9.830226044004833
wit_magnetic_field_xyz:
- -0.12043168412091927
- -35.21748470992007
- -32.84715505683202
sim_true_position_xy:
- -125.8593226965671
- 87.7860595511074
sim_true_heading: 1.977992158698418
sim_true_latitude: 34.69579132099374
sim_true_longitude: 137.4186263608388
sim_true_wheel_angular_velo:
- 0.0
- 0.0
sim_gnss_error_en:
- -0.45895648500203545
- 0.38995030019419585
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
