ublox_latitude: 34.6947491
ublox_longitude: 137.420538
wit_EKF_rpy:
- 0.07478340579051879
- 0.024619501083619853
- 120.43652985818788
whill_local_position_xyz:
- 36.714391022772844
- 0.2078768325312827
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.22006740544260345
whill_steering: 0.38
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.237037037037037
- 7.022222222222222
sim_time: 31.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.003930146732011423
- -0.0016121974994426594
- 0.26274172124648376
wit_linear_acceleration_xyz:
- 0.0068856272150476655
- 0.27637953060047354
- 9.833756244726983
wit_magnetic_field_xyz:
- -4.172364238212635
- -33.99826197796031
- -32.14019978269233
sim_true_position_xy:
- 48.492217863961024
- -27.482150687528847
sim_true_heading: 2.1004775535174165
sim_true_latitude: 34.69475226683617
sim_true_longitude: 137.42052924150175
sim_true_wheel_angular_velo:
- 6.197651374040179
- 7.056638334072913
sim_gnss_error_en:
- 0.801188141822213
- -0.3465255915952806
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.38
- 0.79
sim_perturbation: ''
