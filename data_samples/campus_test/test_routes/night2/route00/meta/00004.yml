ublox_latitude: 34.6957831
ublox_longitude: 137.4186134
wit_EKF_rpy:
- 0.0016784710087157403
- 0.5716719054071928
- 113.81224261248278
whill_local_position_xyz:
- 0.275526258973675
- 0.0008304447473948861
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.004877171256133396
whill_steering: 0.0
whill_throttle: 0.84
whill_LR_wheel_angular_velo:
- 4.074074074074074
- 4.044444444444444
sim_time: 1.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006688945973232665
- -0.002687912701863963
- 0.005742879013787339
wit_linear_acceleration_xyz:
- 0.6577789646102378
- 0.0032464672131920606
- 9.799327266995245
wit_magnetic_field_xyz:
- -0.012091156705545517
- -35.99193710122229
- -32.72355256529677
sim_true_position_xy:
- -126.09811212666544
- 87.68223884186897
sim_true_heading: 1.9826699685342417
sim_true_latitude: 34.69579038509473
sim_true_longitude: 137.4186237546865
sim_true_wheel_angular_velo:
- 4.043775428886737
- 4.058827109762348
sim_gnss_error_en:
- -0.9492675602601849
- -0.8110271518930524
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
