ublox_latitude: 34.6943094
ublox_longitude: 137.420663
wit_EKF_rpy:
- -0.2844782611165289
- -0.16973530528923625
- -162.7174739041274
whill_local_position_xyz:
- 39.38376553014828
- 49.98551057892918
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5757624772116796
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.274074074074074
sim_time: 75.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0022843778103011966
- 0.003160687737105019
- 0.012632897868000226
wit_linear_acceleration_xyz:
- 0.006871291523749309
- -0.03641672345392715
- 9.820644697673464
wit_magnetic_field_xyz:
- -22.502566904784054
- -2.830028232992406
- -31.136647073872908
sim_true_position_xy:
- 60.93525336543194
- -75.59728771526078
sim_true_heading: -2.835229261462804
sim_true_latitude: 34.69431854245548
sim_true_longitude: 137.42066504066395
sim_true_wheel_angular_velo:
- 8.157194972387304
- 8.189629974023353
sim_gnss_error_en:
- -0.18340351190330187
- -1.011493266329156
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
