ublox_latitude: 34.6941717
ublox_longitude: 137.4206893
wit_EKF_rpy:
- 0.0027132026966303698
- -0.3561502850739501
- 18.332454768137072
whill_local_position_xyz:
- 9.660334359371788
- 18.881459761652547
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6413421508224055
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.200000000000001
sim_time: 26.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002303107796031972
- 0.0010484912480884269
- 0.0005424489554052139
wit_linear_acceleration_xyz:
- -0.01673422240276532
- 0.0005309600266407925
- 9.82027302896886
wit_magnetic_field_xyz:
- 40.78817473635253
- -11.207931909043014
- -31.592722647687882
sim_true_position_xy:
- 62.75304461304192
- -91.61128185513674
sim_true_heading: 0.30012848839565454
sim_true_latitude: 34.69417418757921
sim_true_longitude: 137.4206848786489
sim_true_wheel_angular_velo:
- 8.215839032776346
- 8.213701804733008
sim_gnss_error_en:
- 0.401276417108971
- -0.27769554840888944
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
