ublox_latitude: 34.6942967
ublox_longitude: 137.4206641
wit_EKF_rpy:
- -0.10450313677878223
- -0.20307595784374818
- -163.7975400551918
whill_local_position_xyz:
- 39.476834417483104
- 50.80514961534396
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.56500682041947
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.22962962962963
- 8.192592592592593
sim_time: 74.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003407351254120947
- -0.0011941465683539519
- -0.009519266587450856
wit_linear_acceleration_xyz:
- 0.0014942963938892363
- -0.028260774202185986
- 9.8261977432617
wit_magnetic_field_xyz:
- -22.75206569644808
- -3.6304786575154746
- -29.96737915652878
sim_true_position_xy:
- 61.29139729830885
- -76.6922705908935
sim_true_heading: -2.8411429592800483
sim_true_latitude: 34.69430867194255
sim_true_longitude: 137.4206689275003
sim_true_wheel_angular_velo:
- 8.237435398786085
- 8.20807678878091
sim_gnss_error_en:
- -0.4399568066026284
- -1.3290653932855552
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
