ublox_latitude: 34.6940908
ublox_longitude: 137.4207174
wit_EKF_rpy:
- -0.266066773818095
- -0.1731958615635857
- 17.503622451305038
whill_local_position_xyz:
- 10.400332718424478
- 9.25221088522949
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6299063277865091
whill_steering: 0.05
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.081481481481482
- 8.385185185185186
sim_time: 18.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014250866913667823
- 0.004058051424598915
- 0.06524042888054435
wit_linear_acceleration_xyz:
- -0.02577012233751115
- 0.03613607437413787
- 9.853330214887812
wit_magnetic_field_xyz:
- 41.45086169892222
- -9.818266162521226
- -31.254667542864123
sim_true_position_xy:
- 65.64037286212923
- -100.86989172652049
sim_true_heading: 0.29110083258515607
sim_true_latitude: 34.69409072761416
sim_true_longitude: 137.42071638985846
sim_true_wheel_angular_velo:
- 8.112095678003795
- 8.318105947616413
sim_gnss_error_en:
- 0.09388386910246571
- 0.0029573633555885423
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.98
sim_perturbation: ''
