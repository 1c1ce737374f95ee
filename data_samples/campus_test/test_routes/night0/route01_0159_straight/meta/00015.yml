ublox_latitude: 34.6946461
ublox_longitude: 137.4205511
wit_EKF_rpy:
- 0.055627845641130255
- 0.035546500459555146
- -164.05966316768246
whill_local_position_xyz:
- 39.27288502824979
- 12.739179151854513
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5265020677091885
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.340740740740742
- 8.333333333333334
sim_time: 43.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009603838569635341
- -0.0005384881686006009
- -0.027599595337096945
wit_linear_acceleration_xyz:
- -0.03944276391361184
- -0.027547262467612223
- 9.847506029057175
wit_magnetic_field_xyz:
- -23.51230967864497
- -3.4162307015553517
- -30.566910378598266
sim_true_position_xy:
- 50.13388423080953
- -40.14754786606728
sim_true_heading: -2.8719264456069618
sim_true_latitude: 34.69463809721883
sim_true_longitude: 137.42054715781035
sim_true_wheel_angular_velo:
- 8.328595917410231
- 8.236749234481845
sim_gnss_error_en:
- 0.36409973312891514
- 0.89025517887771
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
