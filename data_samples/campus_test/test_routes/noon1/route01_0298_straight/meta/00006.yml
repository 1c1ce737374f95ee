ublox_latitude: 34.6943052
ublox_longitude: 137.4206652
wit_EKF_rpy:
- -0.2605308499734674
- 0.0929740522961571
- -162.6238079225171
whill_local_position_xyz:
- 39.379834353781526
- 50.60230351583299
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.577331437013772
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.296296296296296
sim_time: 76.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017844940667339662
- 0.002280478834265898
- -0.0021129809666175095
wit_linear_acceleration_xyz:
- 0.028527857663589454
- -0.050409773802989465
- 9.808575575046886
wit_magnetic_field_xyz:
- -22.08755902324843
- -1.8812746965080578
- -30.909017216467856
sim_true_position_xy:
- 61.121454668823255
- -76.18326799969434
sim_true_heading: -2.8338537679890314
sim_true_latitude: 34.694313260248975
sim_true_longitude: 137.42066707280213
sim_true_wheel_angular_velo:
- 8.224165679839752
- 8.209264716282345
sim_gnss_error_en:
- -0.1713144080391277
- -0.8898949098513709
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
