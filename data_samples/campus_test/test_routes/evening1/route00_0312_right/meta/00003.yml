ublox_latitude: 34.694698
ublox_longitude: 137.4204908
wit_EKF_rpy:
- -0.16810092977231567
- -0.22126703630064162
- 18.840877403071854
whill_local_position_xyz:
- 5.734303120002475
- 80.57665315779472
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.637602704279352
whill_steering: -0.07
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.177777777777779
sim_time: 78.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0029278723508458604
- 0.0022981229898636595
- -0.020520632679652824
wit_linear_acceleration_xyz:
- 0.004404024102550041
- -0.05665762319607297
- 9.771773023687151
wit_magnetic_field_xyz:
- 40.589028300333155
- -11.731136740706331
- -32.656744747166435
sim_true_position_xy:
- 44.571634025508786
- -32.29051790269117
sim_true_heading: 0.2986637345005687
sim_true_latitude: 34.69470892300768
sim_true_longitude: 137.42048645220348
sim_true_wheel_angular_velo:
- 8.295403659042336
- 8.221078451772707
sim_gnss_error_en:
- 0.40170903519256934
- -1.2068367356196554
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.07
- 0.98
sim_perturbation: ''
