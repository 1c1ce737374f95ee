ublox_latitude: 34.6944948
ublox_longitude: 137.4205669
wit_EKF_rpy:
- -0.08019706652128103
- -0.09061725545302045
- 21.047206091793157
whill_local_position_xyz:
- 7.2807683921823125
- 56.560665071728195
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6681298551918227
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.192592592592593
sim_time: 59.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0032779680046418286
- 0.00218076248117146
- 0.010100156145107756
wit_linear_acceleration_xyz:
- 0.015496745918543234
- -0.003481170539738721
- 9.798316256566705
wit_magnetic_field_xyz:
- 41.17024056044633
- -12.611196335653545
- -32.8821308937994
sim_true_position_xy:
- 51.634389006882145
- -55.3719689310689
sim_true_heading: 0.3309116514824506
sim_true_latitude: 34.69450085982476
sim_true_longitude: 137.4205635332874
sim_true_wheel_angular_velo:
- 8.208678110319552
- 8.229030679146575
sim_gnss_error_en:
- 0.31134101406503745
- -0.67076858757519
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
