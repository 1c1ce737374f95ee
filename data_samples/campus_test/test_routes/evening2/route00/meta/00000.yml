ublox_latitude: 34.6958118
ublox_longitude: 137.4186282
wit_EKF_rpy:
- 0.10931462192293634
- -0.028145779073132093
- 113.15808634692462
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
- 0.014814814814814815
- 0.007407407407407408
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00037187107760862446
- 0.0009037478046830007
- -0.003462466065991884
wit_linear_acceleration_xyz:
- 0.004830834695763493
- 0.01876233392273698
- 9.834011446148866
wit_magnetic_field_xyz:
- -0.2403743426006929
- -35.75010605272773
- -31.51739413520488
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
- 0.1651029669486862
- 2.2725436962612715
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
