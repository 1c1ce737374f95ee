ublox_latitude: 34.6942137
ublox_longitude: 137.4206608
wit_EKF_rpy:
- 0.03499763048864255
- 0.2972650478088707
- 16.142020326420898
whill_local_position_xyz:
- 9.326962891427776
- 24.808422736747097
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6375081376705418
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 6.4222222222222225
- 6.355555555555556
sim_time: 32.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002187561833430277
- -0.0027153658626072113
- 0.003893904865090372
wit_linear_acceleration_xyz:
- 0.4045510387306613
- 0.007996764583904092
- 9.830677388088196
wit_magnetic_field_xyz:
- 41.82584524909781
- -10.447132630523921
- -32.2028077468046
sim_true_position_xy:
- 61.00514454555825
- -85.95253898766377
sim_true_heading: 0.30037235219204916
sim_true_latitude: 34.69422519722719
sim_true_longitude: 137.42066580270108
sim_true_wheel_angular_velo:
- 6.3802096061447555
- 6.390105104520568
sim_gnss_error_en:
- -0.4558150859183424
- -1.2731263790250205
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
