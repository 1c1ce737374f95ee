ublox_latitude: 34.6946774
ublox_longitude: 137.4205439
wit_EKF_rpy:
- 0.1294479326172549
- 0.10985082633185705
- -166.1307152250963
whill_local_position_xyz:
- 38.949730918944546
- 7.310390704532214
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4994324601427078
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.125925925925927
- 7.992592592592593
sim_time: 39.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0023024239753841325
- -0.0034498443779786793
- -0.02694461354831537
wit_linear_acceleration_xyz:
- 0.003348192068146001
- -0.007437350533439308
- 9.844242609306464
wit_magnetic_field_xyz:
- -22.797502246596302
- -5.085072964357767
- -31.50614427636153
sim_true_position_xy:
- 48.52775113547293
- -34.922894864273864
sim_true_heading: -2.9033273063399028
sim_true_latitude: 34.69468519382356
sim_true_longitude: 137.42052962888272
sim_true_wheel_angular_velo:
- 8.09599993492815
- 8.024957842575441
sim_gnss_error_en:
- 1.3106934232924086
- -0.8680184745316977
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
