ublox_latitude: 34.6948418
ublox_longitude: 137.4207075
wit_EKF_rpy:
- 0.07273522911743345
- 0.16076506641567012
- -71.49683754709095
whill_local_position_xyz:
- 29.237192577096646
- 88.68744663118235
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08286688461234781
whill_steering: -0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 7.970370370370371
- 8.125925925925927
sim_time: 99.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0019080982392254723
- -0.0010696935714283957
- 0.006501075126030344
wit_linear_acceleration_xyz:
- -0.005370833376674482
- 0.024114724685392504
- 9.833978500875979
wit_magnetic_field_xyz:
- 16.171815868431164
- 22.401797882967628
- -30.76032683759408
sim_true_position_xy:
- 65.41735570351494
- -18.719529523834822
sim_true_heading: -1.24873695864649
sim_true_latitude: 34.69483125468384
sim_true_longitude: 137.42071396223957
sim_true_wheel_angular_velo:
- 8.068949657078303
- 8.100761479926351
sim_gnss_error_en:
- -0.5953691861819627
- 1.1673588596193953
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.96
sim_perturbation: ''
