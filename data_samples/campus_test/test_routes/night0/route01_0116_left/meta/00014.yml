ublox_latitude: 34.6947521
ublox_longitude: 137.4205229
wit_EKF_rpy:
- 0.14257450668263033
- 0.13526756277185692
- 139.68560883766122
whill_local_position_xyz:
- 37.83631362310873
- 0.4420213631623618
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.5270871470577887
whill_steering: 0.4
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.162962962962963
- 7.4
sim_time: 32.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012238783767095395
- -0.0008594021695943392
- 0.35455563135651
wit_linear_acceleration_xyz:
- -0.023186727848451414
- 0.38367996872430826
- 9.821239016164832
wit_magnetic_field_xyz:
- -13.487273334373725
- -30.478198696217127
- -31.39206780396985
sim_true_position_xy:
- 47.72142104290993
- -28.080616588427098
sim_true_heading: 2.410977225304933
sim_true_latitude: 34.69474687212845
sim_true_longitude: 137.42052082903223
sim_true_wheel_angular_velo:
- 6.177361265299809
- 7.313683309132444
sim_gnss_error_en:
- 0.18555675142701794
- 0.5782870611408784
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.4
- 0.81
sim_perturbation: ''
