ublox_latitude: 34.6957786
ublox_longitude: 137.4186258
wit_EKF_rpy:
- 0.019719832514481707
- 0.21512461565499547
- 114.19345465922501
whill_local_position_xyz:
- 0.4499149062927081
- 0.001091743807087847
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.004560001079705036
whill_steering: -0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 5.044444444444444
- 5.044444444444444
sim_time: 1.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0031302520040793896
- 0.0031453753106615205
- 0.007697446029718419
wit_linear_acceleration_xyz:
- 0.5076443583680186
- 0.00842490241404136
- 9.801200939302344
wit_magnetic_field_xyz:
- -1.3650286757998469
- -36.51678745360521
- -32.8524225215121
sim_true_position_xy:
- -126.25597859760634
- 87.61378732503735
sim_true_heading: 1.9826699685342417
sim_true_latitude: 34.695789768033684
sim_true_longitude: 137.4186220317289
sim_true_wheel_angular_velo:
- 5.048572150080456
- 5.063623830956068
sim_gnss_error_en:
- 0.34422745007511624
- -1.236074807655767
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
