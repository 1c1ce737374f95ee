ublox_latitude: 34.6957838
ublox_longitude: 137.4186345
wit_EKF_rpy:
- 0.12676660179470892
- 0.40131671635328214
- 114.09823391217223
whill_local_position_xyz:
- 0.013722222178755183
- 1.0496088585886428e-06
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 9.352229819561173e-05
whill_steering: 0.01
whill_throttle: 0.4
whill_LR_wheel_angular_velo:
- 0.5703703703703704
- 0.5925925925925926
sim_time: 0.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0023781402259967573
- -0.0007336846141363259
- 0.001780140821143566
wit_linear_acceleration_xyz:
- 0.2868426863964681
- 0.021880993675966205
- 9.80991626310556
wit_magnetic_field_xyz:
- -1.1265490649695273
- -36.33008316394361
- -31.81730316395155
sim_true_position_xy:
- -125.86977780688538
- 87.78155024773766
sim_true_heading: 1.9779921586984184
sim_true_latitude: 34.69579128034431
sim_true_longitude: 137.4186262467315
sim_true_wheel_angular_velo:
- 0.5679322829992601
- 0.5679322829992601
sim_gnss_error_en:
- 0.7599342997664703
- -0.8286823194052689
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
