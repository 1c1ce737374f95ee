ublox_latitude: 34.6957811
ublox_longitude: 137.4186242
wit_EKF_rpy:
- -0.12953166289899454
- 0.09248177439741986
- 114.02434457867501
whill_local_position_xyz:
- 0.27474956270703094
- 0.0004150112927265515
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.003060277853738104
whill_steering: 0.0
whill_throttle: 0.84
whill_LR_wheel_angular_velo:
- 4.02962962962963
- 4.044444444444444
sim_time: 1.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0027735819180314553
- 0.001793155103040733
- 0.0073991558336828425
wit_linear_acceleration_xyz:
- 0.67306579559084
- -0.018285655907311044
- 9.802940812750906
wit_magnetic_field_xyz:
- -0.7324483064430838
- -35.84405025825988
- -32.37977404040639
sim_true_position_xy:
- -126.09825507930606
- 87.6825680257039
sim_true_heading: 1.9812111874795795
sim_true_latitude: 34.69579038806207
sim_true_longitude: 137.41862375312627
sim_true_wheel_angular_velo:
- 4.039885346074305
- 4.0627171925747785
sim_gnss_error_en:
- 0.04332486584538786
- -1.027524995858799
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
