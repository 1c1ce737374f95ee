ublox_latitude: 34.6941067
ublox_longitude: 137.4207183
wit_EKF_rpy:
- -0.0370340614602072
- 0.17874907571388138
- 20.98210835441227
whill_local_position_xyz:
- 10.152192848015636
- 11.739996314154654
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6550571632031643
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.318518518518518
- 8.185185185185185
sim_time: 20.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001994186494542915
- -0.0006799621780052949
- -0.04107025475484324
wit_linear_acceleration_xyz:
- 0.0027338169018609627
- -0.05796571490834582
- 9.80825822700468
wit_magnetic_field_xyz:
- 41.23441747847195
- -12.633577155200427
- -32.03454618944479
sim_true_position_xy:
- 64.83633726496002
- -98.48591258822951
sim_true_heading: 0.3180713399060071
sim_true_latitude: 34.69411221754215
sim_true_longitude: 137.4207076149092
sim_true_wheel_angular_velo:
- 8.315697772450275
- 8.17786533635172
sim_gnss_error_en:
- 0.9809714703666756
- -0.6119761464272819
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
