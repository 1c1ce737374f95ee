ublox_latitude: 34.6957797
ublox_longitude: 137.4186272
wit_EKF_rpy:
- 0.4721855501740705
- 0.5077680957362812
- 114.2301819687619
whill_local_position_xyz:
- 0.8877491831435123
- -0.0007060658639094205
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.002185554533315137
whill_steering: 0.02
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.303703703703704
- 6.348148148148148
sim_time: 1.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003213612565644018
- -0.0011206245863721836
- 0.014807738721860555
wit_linear_acceleration_xyz:
- 0.2350261784548812
- 0.09407202323127686
- 9.838477241651685
wit_magnetic_field_xyz:
- -0.35920213543749646
- -35.49034405287246
- -32.52554512044846
sim_true_position_xy:
- -126.65573939703116
- 87.4430423896333
sim_true_heading: 1.980573353567542
sim_true_latitude: 34.695788228840534
sim_true_longitude: 137.41861766873183
sim_true_wheel_angular_velo:
- 6.317488368477361
- 6.3570553291753615
sim_gnss_error_en:
- 0.8706995073489155
- -0.9469122289199612
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
