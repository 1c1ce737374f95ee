ublox_latitude: 34.6957793
ublox_longitude: 137.4186291
wit_EKF_rpy:
- 0.04913306148355729
- 0.0021935235094390467
- 112.47668822870484
whill_local_position_xyz:
- 0.0
- 0.0
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0
whill_steering: 0.01
whill_throttle: 0.2
whill_LR_wheel_angular_velo:
- -0.0
- 0.0
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016154714342245437
- -0.00042854259725098767
- 0.003032222593948668
wit_linear_acceleration_xyz:
- -0.00037594425077961606
- 0.008420830520202732
- 9.819822253460842
wit_magnetic_field_xyz:
- -0.1358781182737746
- -37.25886728636234
- -31.94347253176487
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
- 0.25342759524780595
- -1.3354590256393328
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
