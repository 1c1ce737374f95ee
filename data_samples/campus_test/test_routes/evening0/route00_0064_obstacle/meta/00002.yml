ublox_latitude: 34.6940585
ublox_longitude: 137.4207318
wit_EKF_rpy:
- -0.043080405011871346
- 0.011877600565221342
- 15.152174841969535
whill_local_position_xyz:
- 10.45603107479204
- 6.801948310305151
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5607748832163026
whill_steering: 0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.266666666666667
sim_time: 16.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011301384949641128
- -0.00011229177720299514
- -0.013267511897300186
wit_linear_acceleration_xyz:
- -0.013147333526784787
- -0.024497989795693505
- 9.822431330109596
wit_magnetic_field_xyz:
- 41.50332392385915
- -9.147938081305467
- -31.673832703346974
sim_true_position_xy:
- 66.27415139526025
- -103.21971183902652
sim_true_heading: 0.22300654138572762
sim_true_latitude: 34.69406954561584
sim_true_longitude: 137.4207233066445
sim_true_wheel_angular_velo:
- 8.293377882551313
- 8.249224371894256
sim_gnss_error_en:
- 0.7771415767686825
- -1.220393951469645
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.99
sim_perturbation: ''
