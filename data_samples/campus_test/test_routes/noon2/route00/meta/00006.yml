ublox_latitude: 34.6958026
ublox_longitude: 137.4186229
wit_EKF_rpy:
- 0.10271834906194152
- 0.14998428291532584
- 114.5691312392745
whill_local_position_xyz:
- 0.6603885607363397
- 0.0006319835456309397
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0005832513526223838
whill_steering: 0.0
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 5.814814814814815
- 5.82962962962963
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008224142366753854
- -0.0022204897921179055
- -0.0034369753049864563
wit_linear_acceleration_xyz:
- 0.3188742214909157
- 0.015399520302456504
- 9.7680912103103
wit_magnetic_field_xyz:
- -1.0074982406655038
- -36.57692868050227
- -32.780118030811366
sim_true_position_xy:
- -126.44542245930569
- 87.53278578300981
sim_true_heading: 1.9783233570256327
sim_true_latitude: 34.69578903783919
sim_true_longitude: 137.4186199641349
sim_true_wheel_angular_velo:
- 5.823294054018259
- 5.821527662939781
sim_gnss_error_en:
- 0.27054316358096614
- 1.5095938571585539
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
