ublox_latitude: 34.6958069
ublox_longitude: 137.4186306
wit_EKF_rpy:
- -0.010146850409208123
- 0.09822139466363504
- 114.51538924798206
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
- -0.007407407407407408
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013276225680392537
- -0.002693818888016991
- -0.003564343863765529
wit_linear_acceleration_xyz:
- -0.01682066991020991
- -0.0017376728752432555
- 9.812041852376622
wit_magnetic_field_xyz:
- -1.1610977165156504
- -35.889772885788965
- -32.94883514172254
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
- 0.38462595912741115
- 1.7234132810756724
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
