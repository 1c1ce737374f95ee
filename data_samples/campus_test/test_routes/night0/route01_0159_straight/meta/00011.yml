ublox_latitude: 34.6946545
ublox_longitude: 137.4205465
wit_EKF_rpy:
- 0.28649616094227354
- 0.17236661618213275
- -161.19305616448702
whill_local_position_xyz:
- 39.24460063348712
- 11.491709098496754
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5747374909753753
whill_steering: -0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.222222222222223
sim_time: 42.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008199514184468926
- -0.0022314031293817213
- -0.05766900939287053
wit_linear_acceleration_xyz:
- 0.003799958684594049
- -0.024925800215443016
- 9.816932656119445
wit_magnetic_field_xyz:
- -23.28568505908884
- -1.9069096798624436
- -29.95032112974125
sim_true_position_xy:
- 49.77750874524531
- -38.95913155674901
sim_true_heading: -2.823703355089092
sim_true_latitude: 34.69464880996324
sim_true_longitude: 137.42054326842248
sim_true_wheel_angular_velo:
- 8.309974297992879
- 8.12093779896918
sim_gnss_error_en:
- 0.3005128820662303
- 0.636296918680316
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 1.0
sim_perturbation: ''
