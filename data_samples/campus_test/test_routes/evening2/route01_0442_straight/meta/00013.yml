ublox_latitude: 34.6939681
ublox_longitude: 137.4206374
wit_EKF_rpy:
- 0.1748655939648567
- 0.18105109041418224
- 103.16255979365664
whill_local_position_xyz:
- 53.472882637313354
- 87.3899071933111
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.07806673090779115
whill_steering: 0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.325925925925926
sim_time: 113.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003566048662750705
- 0.00247100444700316
- 0.031091425776283942
wit_linear_acceleration_xyz:
- -0.019749968276691378
- 0.06842075387514207
- 9.766279096928459
wit_magnetic_field_xyz:
- 6.901571482737067
- -36.275372945549734
- -31.85268247224926
sim_true_position_xy:
- 57.99300061769957
- -115.20975984838584
sim_true_heading: 1.7844473288541396
sim_true_latitude: 34.693961464360356
sim_true_longitude: 137.42063292652222
sim_true_wheel_angular_velo:
- 8.204827494094884
- 8.309308985665213
sim_gnss_error_en:
- 0.40831534599183633
- 0.736235146442359
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 1.0
sim_perturbation: ''
