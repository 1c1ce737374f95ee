ublox_latitude: 34.6942941
ublox_longitude: 137.4206686
wit_EKF_rpy:
- -0.2876721158703349
- 0.023050254071725968
- -162.89729315660168
whill_local_position_xyz:
- 39.37706605575448
- 51.22313003864331
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5724530282928613
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.348148148148148
sim_time: 76.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0028983683790805496
- 0.0031120716889489345
- -0.010795881173008042
wit_linear_acceleration_xyz:
- 0.018274836106107535
- -0.06592103068480591
- 9.81185287399898
wit_magnetic_field_xyz:
- -22.194920449530567
- -2.8091125624992332
- -30.929395186257423
sim_true_position_xy:
- 61.30776643312397
- -76.77363192797651
sim_true_heading: -2.838648639895552
sim_true_latitude: 34.694307938527
sim_true_longitude: 137.42066910614528
sim_true_wheel_angular_velo:
- 8.303982124025874
- 8.26132047730325
sim_gnss_error_en:
- -0.044208156583217084
- -1.529905049843999
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
