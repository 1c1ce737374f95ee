ublox_latitude: 34.6942748
ublox_longitude: 137.4206813
wit_EKF_rpy:
- 0.06826215142084802
- 0.1088029934114322
- -161.6527822140676
whill_local_position_xyz:
- 39.83517258245825
- 54.37877541379885
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5819682741753425
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 0.3703703703703704
- 0.3851851851851852
sim_time: 78.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00011165592127615725
- 0.002154695270060811
- 0.0020320008656774793
wit_linear_acceleration_xyz:
- -0.09648164202138132
- 0.011845714455784095
- 9.849457256799468
wit_magnetic_field_xyz:
- -22.272045610625813
- -2.386031992724191
- -31.466895667595512
sim_true_position_xy:
- 62.21070031810134
- -79.73939933825753
sim_true_heading: -2.8177840514470813
sim_true_latitude: 34.69428120418906
sim_true_longitude: 137.420678960447
sim_true_wheel_angular_velo:
- 0.37242211405833453
- 0.37848266227729566
sim_gnss_error_en:
- 0.2130538758224331
- -0.709252111958613
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
