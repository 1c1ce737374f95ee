ublox_latitude: 34.6957928
ublox_longitude: 137.4186252
wit_EKF_rpy:
- -0.01700392666976918
- 0.3583524951367656
- 113.66586323764443
whill_local_position_xyz:
- 0.013444444433889735
- -5.211301977357624e-07
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -2.105071826504496e-05
whill_steering: 0.0
whill_throttle: 0.4
whill_LR_wheel_angular_velo:
- 0.562962962962963
- 0.5703703703703704
sim_time: 0.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.000648639919382778
- 0.004040862973876875
- 0.0007733758595036205
wit_linear_acceleration_xyz:
- 0.23827727101762658
- -0.002866782552827976
- 9.868511172640408
wit_magnetic_field_xyz:
- -0.3407006660374475
- -35.906679276695584
- -31.418336040588965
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
- -0.0917176214886695
- 0.16962542558458268
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
