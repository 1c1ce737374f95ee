ublox_latitude: 34.6947336
ublox_longitude: 137.4205192
wit_EKF_rpy:
- 0.12148680471003126
- 0.003153126561539187
- 151.74416858102305
whill_local_position_xyz:
- 37.848464861700144
- 0.6607782370403698
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.7297172090810127
whill_steering: 0.38
whill_throttle: 0.78
whill_LR_wheel_angular_velo:
- 6.022222222222222
- 7.192592592592593
sim_time: 35.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.005145282780424008
- -0.0013139287780399706
- 0.3775501906481423
wit_linear_acceleration_xyz:
- 0.02168445769602563
- 0.39385386532583694
- 9.771751253281938
wit_magnetic_field_xyz:
- -16.962460563427953
- -25.025291926915077
- -32.14527307364973
sim_true_position_xy:
- 47.47331420717163
- -28.52374644291819
sim_true_heading: 2.6205954211596403
sim_true_latitude: 34.69474287763988
sim_true_longitude: 137.42051812118262
sim_true_wheel_angular_velo:
- 6.031869449870702
- 7.236894449144765
sim_gnss_error_en:
- 0.10167377787954625
- -1.0316116091782244
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.38
- 0.78
sim_perturbation: ''
