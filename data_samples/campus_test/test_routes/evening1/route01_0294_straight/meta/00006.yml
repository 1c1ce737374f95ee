ublox_latitude: 34.6942922
ublox_longitude: 137.4206699
wit_EKF_rpy:
- 0.19636922221546366
- -0.02607441164336939
- -164.05060192164404
whill_local_position_xyz:
- 39.7818211295328
- 51.74045833899118
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.540716297091387
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.451851851851853
- 8.244444444444445
sim_time: 75.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006699435467502961
- 0.0025997526808299296
- -0.012183710278573226
wit_linear_acceleration_xyz:
- 0.015589544608602898
- 0.018325517008008697
- 9.840828510694145
wit_magnetic_field_xyz:
- -23.01379343111251
- -3.6239986531566415
- -31.224961289550652
sim_true_position_xy:
- 61.446223139817086
- -77.19846517789057
sim_true_heading: -2.859477242755879
sim_true_latitude: 34.69430410894916
sim_true_longitude: 137.42067061721548
sim_true_wheel_angular_velo:
- 8.317436310569287
- 8.279193879101822
sim_gnss_error_en:
- -0.06599259974806033
- -1.3226575272749077
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
