ublox_latitude: 34.6939605
ublox_longitude: 137.4206425
wit_EKF_rpy:
- 0.1662090107013897
- 0.2362532789848111
- 102.02148079899794
whill_local_position_xyz:
- 53.89027296149451
- 86.85859426431301
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.09626837595214414
whill_steering: 0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.192592592592593
sim_time: 114.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.000169863815287828
- -0.003420985624751814
- 0.004729871210947064
wit_linear_acceleration_xyz:
- 0.004172171623936835
- 0.034072848657421065
- 9.766672818029841
wit_magnetic_field_xyz:
- 6.355082327288515
- -35.740768517375386
- -31.10171583624477
sim_true_position_xy:
- 58.3326475793073
- -115.16285409343251
sim_true_heading: 1.7756127000270485
sim_true_latitude: 34.69396188716309
sim_true_longitude: 137.42063663337916
sim_true_wheel_angular_velo:
- 8.19001237632864
- 8.208278554976692
sim_gnss_error_en:
- 0.5414714736873596
- -0.15491232126848195
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.98
sim_perturbation: ''
