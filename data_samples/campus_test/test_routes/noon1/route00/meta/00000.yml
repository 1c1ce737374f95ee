ublox_latitude: 34.6957832
ublox_longitude: 137.4186416
wit_EKF_rpy:
- 0.22970068228467636
- 0.11317594382952796
- 114.06109637371547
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
- -0.0
- 0.007407407407407408
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011981648381848382
- -0.0007969522382908264
- 0.0024991591532335542
wit_linear_acceleration_xyz:
- -0.019395065553283252
- 0.03936386047884388
- 9.81873873962437
wit_magnetic_field_xyz:
- -0.18193541881402817
- -35.639403137747
- -32.18116173557983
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
- 1.395030571059376
- -0.8992989154952364
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
