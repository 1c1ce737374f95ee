ublox_latitude: 34.6947524
ublox_longitude: 137.4205191
wit_EKF_rpy:
- 0.1283288315415415
- -0.07375189218608563
- 150.31607964781833
whill_local_position_xyz:
- 38.25033035783171
- 0.7366839214883343
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.7122661949446916
whill_steering: 0.39
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.125925925925926
- 7.437037037037038
sim_time: 33.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00019090051174287326
- -0.0015658778770070935
- 0.3830560760443652
wit_linear_acceleration_xyz:
- -0.009580961424520903
- 0.410246411620848
- 9.820611420568554
wit_magnetic_field_xyz:
- -17.027048297472657
- -25.84206846471346
- -31.06875439301629
sim_true_position_xy:
- 47.41998605896654
- -28.486157614163105
sim_true_heading: 2.5962009614958106
sim_true_latitude: 34.694743216478884
sim_true_longitude: 137.42051753916417
sim_true_wheel_angular_velo:
- 6.133822935305275
- 7.362285052786565
sim_gnss_error_en:
- 0.139385683501644
- 1.0213107960864214
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.39
- 0.81
sim_perturbation: ''
