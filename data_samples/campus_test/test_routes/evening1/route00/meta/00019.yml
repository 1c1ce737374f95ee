ublox_latitude: 34.6957678
ublox_longitude: 137.4185963
wit_EKF_rpy:
- -0.19465627465063942
- 0.08434018770786471
- 119.73762262207171
whill_local_position_xyz:
- 4.012248369288833
- 0.06782027537354081
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1066279590473484
whill_steering: 0.27
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.962962962962963
- 7.474074074074075
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0018602992510818595
- 0.003356420226475456
- 0.15326301984756605
wit_linear_acceleration_xyz:
- 0.01891262208063057
- 0.1300644683692375
- 9.796522270847069
wit_magnetic_field_xyz:
- -3.5514674569861784
- -35.29729693579547
- -33.07193959562925
sim_true_position_xy:
- -129.50234883651228
- 86.13941716781345
sim_true_heading: 2.0850285941664035
sim_true_latitude: 34.69577647723304
sim_true_longitude: 137.41858660079953
sim_true_wheel_angular_velo:
- 6.983479594234409
- 7.4792852717384815
sim_gnss_error_en:
- 0.8875465883786127
- -0.9648453953476341
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
