ublox_latitude: 34.694481
ublox_longitude: 137.4205674
wit_EKF_rpy:
- 0.09816125122791965
- 0.1281301483116186
- 17.002861479322263
whill_local_position_xyz:
- 7.627742125772187
- 56.250886910041
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6431494795124624
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.162962962962963
- 8.296296296296296
sim_time: 56.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0024690596502352246
- 0.0027169176766016294
- 0.022737317505987543
wit_linear_acceleration_xyz:
- -0.010908260614823166
- 0.04574810293358865
- 9.846340844818641
wit_magnetic_field_xyz:
- 41.22102195442151
- -10.51772125500079
- -32.3268545265721
sim_true_position_xy:
- 51.83327058689534
- -55.90288546207311
sim_true_heading: 0.3132611113300334
sim_true_latitude: 34.69449607398002
sim_true_longitude: 137.42056570383136
sim_true_wheel_angular_velo:
- 8.177137810448377
- 8.251626593421685
sim_gnss_error_en:
- 0.15231510971748458
- -1.6768439442604728
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
