ublox_latitude: 34.6946987
ublox_longitude: 137.4204829
wit_EKF_rpy:
- -0.14590579594559752
- 0.22734900210362274
- 14.930846389485916
whill_local_position_xyz:
- 6.223958017215678
- 80.70488814151773
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6014941115062458
whill_steering: -0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.222222222222223
sim_time: 76.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012702019121847681
- 0.001966528910752756
- -0.008556232751018453
wit_linear_acceleration_xyz:
- -0.01682164968723063
- -0.03456838689200723
- 9.83963009030348
wit_magnetic_field_xyz:
- 41.37092681399643
- -9.265354904149884
- -32.748395614853806
sim_true_position_xy:
- 44.6042464175311
- -32.53512585851672
sim_true_heading: 0.2750219681977004
sim_true_latitude: 34.6947067180397
sim_true_longitude: 137.42048680812024
sim_true_wheel_angular_velo:
- 8.203319038671616
- 8.175083251684027
sim_gnss_error_en:
- -0.3599289966162239
- -0.8932068882868367
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.98
sim_perturbation: ''
