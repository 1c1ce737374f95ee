ublox_latitude: 34.6945442
ublox_longitude: 137.4205631
wit_EKF_rpy:
- 0.29320340102646586
- 0.26256722091331197
- 17.189178275628276
whill_local_position_xyz:
- 7.762477053223198
- 61.620088313659245
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6253323160174526
whill_steering: 0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.22962962962963
- 8.325925925925926
sim_time: 61.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006732343126326295
- -0.000645932161576412
- 0.02841648206991392
wit_linear_acceleration_xyz:
- -0.011631064429857983
- 0.08379418520121626
- 9.811652970198649
wit_magnetic_field_xyz:
- 41.33248310290432
- -11.123579595953403
- -32.34583265926904
sim_true_position_xy:
- 50.18604129436083
- -50.50882265035761
sim_true_heading: 0.30943566230990527
sim_true_latitude: 34.694544697699385
sim_true_longitude: 137.42054772643365
sim_true_wheel_angular_velo:
- 8.262024500523252
- 8.343582344937234
sim_gnss_error_en:
- 1.412179585050075
- -0.05830760213705358
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 1.0
sim_perturbation: ''
