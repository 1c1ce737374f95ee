ublox_latitude: 34.6945039
ublox_longitude: 137.4205592
wit_EKF_rpy:
- -0.11560248667788538
- -0.37427627863427887
- 17.058411295231892
whill_local_position_xyz:
- 7.42712102640589
- 58.72973562501891
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6431708477866478
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.355555555555556
- 8.318518518518518
sim_time: 58.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008629865911116866
- 0.0020810986671185925
- -0.023528232244957346
wit_linear_acceleration_xyz:
- 0.031141349008916484
- -0.04846839386514
- 9.869893793661703
wit_magnetic_field_xyz:
- 41.35936709344905
- -10.319552641087672
- -32.66290314590452
sim_true_position_xy:
- 51.04799158915192
- -53.54653625141249
sim_true_heading: 0.31351950420812935
sim_true_latitude: 34.69451731483064
sim_true_longitude: 137.42055713350663
sim_true_wheel_angular_velo:
- 8.362000277211735
- 8.288444298168526
sim_gnss_error_en:
- 0.18631884193856205
- -1.4851663815758678
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
