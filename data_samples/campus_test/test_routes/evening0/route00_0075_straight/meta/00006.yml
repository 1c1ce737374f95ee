ublox_latitude: 34.6941014
ublox_longitude: 137.4207187
wit_EKF_rpy:
- -0.0291624107799908
- 0.019507139539468848
- 21.538436747610376
whill_local_position_xyz:
- 10.179809788105219
- 11.43212261374668
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6650898864803931
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.192592592592593
sim_time: 20.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016058201547997494
- -0.0005673912701927424
- -0.029411244481004153
wit_linear_acceleration_xyz:
- 0.007762460056191669
- -0.0421281230350919
- 9.835554815985804
wit_magnetic_field_xyz:
- 40.89025100025252
- -12.425498012490074
- -32.01377237371953
sim_true_position_xy:
- 64.93452649068793
- -98.77913330122969
sim_true_heading: 0.3278215198593557
sim_true_latitude: 34.6941095743597
sim_true_longitude: 137.42070868651047
sim_true_wheel_angular_velo:
- 8.300034648106394
- 8.19020125225665
sim_gnss_error_en:
- 0.9198452450257084
- -0.9070695950380925
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
