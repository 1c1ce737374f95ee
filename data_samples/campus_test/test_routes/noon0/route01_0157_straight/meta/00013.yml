ublox_latitude: 34.694663
ublox_longitude: 137.4205364
wit_EKF_rpy:
- 0.11017900309816057
- -0.5090117821171551
- -161.1944746309037
whill_local_position_xyz:
- 38.98043420174445
- 8.91863983647372
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5508209196415095
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.348148148148148
sim_time: 42.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0035931765919933138
- -0.003362098316014443
- 0.0692854587801326
wit_linear_acceleration_xyz:
- 0.020227981470497102
- 0.10320747163387976
- 9.780827457729306
wit_magnetic_field_xyz:
- -23.614940770763685
- -2.3622709960782635
- -31.944379787999953
sim_true_position_xy:
- 49.00638703555693
- -36.744945316279185
sim_true_heading: -2.8398807297775357
sim_true_latitude: 34.69466876931311
sim_true_longitude: 137.42053485257975
sim_true_wheel_angular_velo:
- 8.201697520318175
- 8.418940352966
sim_gnss_error_en:
- 0.13787906071355313
- -0.6414555200879627
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
