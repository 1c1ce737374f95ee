ublox_latitude: 34.6947594
ublox_longitude: 137.4205321
wit_EKF_rpy:
- 0.10307379379097598
- -0.01863735958186511
- 122.2963257437104
whill_local_position_xyz:
- 36.89054607968812
- 0.0800494265219681
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.22294538132578195
whill_steering: 0.34
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.325925925925926
- 7.2
sim_time: 31.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0011003703082392172
- -0.0016966868185715486
- 0.24018429557228213
wit_linear_acceleration_xyz:
- -0.007908315387763489
- 0.259980232265563
- 9.846157304069518
wit_magnetic_field_xyz:
- -4.948967322133251
- -34.456733992469715
- -31.243396698647466
sim_true_position_xy:
- 48.50506071411351
- -27.44843691972279
sim_true_heading: 2.1071750283661626
sim_true_latitude: 34.694752570741166
sim_true_longitude: 137.4205293816699
sim_true_wheel_angular_velo:
- 6.341325913797201
- 7.111259674636625
sim_gnss_error_en:
- 0.24740513809127057
- 0.7563240996256211
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.34
- 0.81
sim_perturbation: ''
