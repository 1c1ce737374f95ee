ublox_latitude: 34.6947186
ublox_longitude: 137.4204903
wit_EKF_rpy:
- -0.030083811900135683
- -0.21273553659747452
- 3.4786975932917903
whill_local_position_xyz:
- 5.796046311759869
- 83.0369410098934
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.3699068051023948
whill_steering: -0.31
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.577777777777778
- 7.770370370370371
sim_time: 80.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003604179567606841
- 0.0027415172752053114
- -0.2467244440547103
wit_linear_acceleration_xyz:
- 0.0030585977187804012
- -0.31031477089105786
- 9.801344062520208
wit_magnetic_field_xyz:
- 41.538852068821626
- -3.9956016745858047
- -32.54381578674259
sim_true_position_xy:
- 44.06533320860249
- -29.874212939459976
sim_true_heading: 0.030485920204461614
sim_true_latitude: 34.694730704298436
sim_true_longitude: 137.42048092659195
sim_true_wheel_angular_velo:
- 8.608356158719392
- 7.804312627695661
sim_gnss_error_en:
- 0.8622111832358554
- -1.341243434003054
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.31
- 0.98
sim_perturbation: ''
