ublox_latitude: 34.6957788
ublox_longitude: 137.4186344
wit_EKF_rpy:
- 0.21548574530319628
- -0.01125004860908103
- 113.98970860414362
whill_local_position_xyz:
- 0.14149994989424566
- -0.00010172292854826172
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0013063669165553455
whill_steering: 0.0
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.6814814814814816
- 2.688888888888889
sim_time: 0.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001875545129564431
- 0.0002648851947507205
- -0.0003050302501014509
wit_linear_acceleration_xyz:
- 0.5908206766523008
- 0.03628459954840226
- 9.838402072350124
wit_magnetic_field_xyz:
- -1.0278581470522514
- -35.391390014396734
- -32.613650822748305
sim_true_position_xy:
- -125.98060745192629
- 87.73383296700095
sim_true_heading: 1.9768400132285784
sim_true_latitude: 34.695790850193426
sim_true_longitude: 137.41862503713463
sim_true_wheel_angular_velo:
- 2.7030215528009056
- 2.6958329953067186
sim_gnss_error_en:
- 0.8610451864927199
- -1.33595513855089
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
