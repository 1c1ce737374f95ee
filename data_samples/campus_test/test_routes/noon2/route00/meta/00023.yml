ublox_latitude: 34.6957856
ublox_longitude: 137.4185799
wit_EKF_rpy:
- 0.18250932041211018
- 0.024655534882920736
- 133.16441076544353
whill_local_position_xyz:
- 5.115566182841408
- 0.24893144813666584
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.32774778511101565
whill_steering: 0.43
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.644444444444445
- 7.711111111111111
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011822615804717679
- -0.0035265790855245026
- 0.3249464361348367
wit_linear_acceleration_xyz:
- -0.01532452363323853
- 0.3825963942836597
- 9.791290935298532
wit_magnetic_field_xyz:
- -10.621223915661075
- -32.1545777032922
- -32.60398085748144
sim_true_position_xy:
- -130.43046314507504
- 85.546652271396
sim_true_heading: 2.304757155215393
sim_true_latitude: 34.695771133762584
sim_true_longitude: 137.4185764713758
sim_true_wheel_angular_velo:
- 6.651018393024393
- 7.7082717449338425
sim_gnss_error_en:
- 0.31705622761581703
- 1.6001182134722953
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
