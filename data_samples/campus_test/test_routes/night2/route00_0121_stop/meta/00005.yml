ublox_latitude: 34.6942084
ublox_longitude: 137.4206649
wit_EKF_rpy:
- 0.18243041791449155
- 0.22585810754947774
- 15.841354130588275
whill_local_position_xyz:
- 9.374920180812548
- 24.065887590926447
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6321141633333345
whill_steering: 0.01
whill_throttle: 0.4
whill_LR_wheel_angular_velo:
- 1.6074074074074074
- 1.6074074074074074
sim_time: 31.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00010001639447292093
- -0.0037492751686131246
- 0.00018848864150976404
wit_linear_acceleration_xyz:
- -0.027476029165585225
- 0.030770169210963108
- 9.7887016180226
wit_magnetic_field_xyz:
- 41.61921118240529
- -9.900996325012553
- -32.375159213801055
sim_true_position_xy:
- 61.21830171599129
- -86.6464940784091
sim_true_heading: 0.29476868893739416
sim_true_latitude: 34.69421894170289
sim_true_longitude: 137.42066812902215
sim_true_wheel_angular_velo:
- 1.6042160980478117
- 1.6039978004484494
sim_gnss_error_en:
- -0.29304631581987794
- -1.1650388599109192
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.4
sim_perturbation: ''
