ublox_latitude: 34.6946455
ublox_longitude: 137.4205564
wit_EKF_rpy:
- 0.03789788350457103
- -0.01259443674052492
- -160.25382175356933
whill_local_position_xyz:
- 39.0512473506325
- 10.993650411283888
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.60126222025638
whill_steering: -0.03
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 8.125925925925927
sim_time: 42.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002666603708613148
- -0.0027577937787941023
- 0.011687529267670164
wit_linear_acceleration_xyz:
- -0.031170766194214904
- 0.023728660312888516
- 9.838148655432537
wit_magnetic_field_xyz:
- -22.524655512396304
- -1.2180551149830539
- -31.321765297832236
sim_true_position_xy:
- 49.553325244868766
- -38.4613532560339
sim_true_heading: -2.801560079929753
sim_true_latitude: 34.69465329709113
sim_true_longitude: 137.42054082172785
sim_true_wheel_angular_velo:
- 8.120155581121514
- 8.159688281247982
sim_gnss_error_en:
- 1.4297373833825566
- -0.8679321020038534
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.97
sim_perturbation: ''
