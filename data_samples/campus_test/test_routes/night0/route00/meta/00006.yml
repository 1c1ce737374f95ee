ublox_latitude: 34.695794
ublox_longitude: 137.4186172
wit_EKF_rpy:
- -0.13222237408737195
- 0.47062492077431384
- 113.6218090625951
whill_local_position_xyz:
- 0.6576944346473376
- 4.868324544524998e-07
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0005786013914547345
whill_steering: -0.01
whill_throttle: 0.84
whill_LR_wheel_angular_velo:
- 5.711111111111111
- 5.770370370370371
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00048795655932356663
- 0.0041345569134353536
- -0.0037908999634579097
wit_linear_acceleration_xyz:
- 0.30791859256068
- -0.02608718324848617
- 9.857403107790491
wit_magnetic_field_xyz:
- -0.14032734441329667
- -35.81390315094338
- -31.71605262052428
sim_true_position_xy:
- -126.44272242996571
- 87.53447414722216
sim_true_heading: 1.9775367149172158
sim_true_latitude: 34.695789053058924
sim_true_longitude: 137.418619993603
sim_true_wheel_angular_velo:
- 5.723952964138142
- 5.713048664304558
sim_gnss_error_en:
- -0.25746558489353544
- 0.5541426721777796
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
