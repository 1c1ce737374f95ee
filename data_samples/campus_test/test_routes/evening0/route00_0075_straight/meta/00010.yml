ublox_latitude: 34.6941119
ublox_longitude: 137.4207182
wit_EKF_rpy:
- 0.14615723636178737
- 0.5600265266713502
- 19.185303832742502
whill_local_position_xyz:
- 10.08948076879864
- 12.665861002900407
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6225363132006454
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.207407407407407
sim_time: 21.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013769943325355675
- -0.0010560191452968172
- -0.035979018310670914
wit_linear_acceleration_xyz:
- -0.007190903924934206
- -0.020362963009034347
- 9.82948689311159
wit_magnetic_field_xyz:
- 41.2572972843176
- -11.052718822759434
- -31.30601706617227
sim_true_position_xy:
- 64.5607684644924
- -97.59990085748107
sim_true_heading: 0.2855999574086856
sim_true_latitude: 34.694120204325266
sim_true_longitude: 137.42070460745674
sim_true_wheel_angular_velo:
- 8.311403764620538
- 8.186752035174369
sim_gnss_error_en:
- 1.247516977370661
- -0.9174757151200487
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
