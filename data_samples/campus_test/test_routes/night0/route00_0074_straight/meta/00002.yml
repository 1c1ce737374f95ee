ublox_latitude: 34.6940961
ublox_longitude: 137.4207163
wit_EKF_rpy:
- -0.12093976091879242
- 0.13406956850808346
- 19.28286815755337
whill_local_position_xyz:
- 10.354598454825785
- 9.866934268996717
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6593185378735478
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.051851851851852
- 8.355555555555556
sim_time: 19.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006622147864156974
- 0.003623215679530338
- 0.0544290701283547
wit_linear_acceleration_xyz:
- -0.03417010312944988
- 0.04757569580703426
- 9.854417990685347
wit_magnetic_field_xyz:
- 41.00990314914015
- -11.345181950882388
- -30.628279662123564
sim_true_position_xy:
- 65.45495456123244
- -100.28356915883725
sim_true_heading: 0.3205230679663371
sim_true_latitude: 34.69409601290707
sim_true_longitude: 137.42071436627447
sim_true_wheel_angular_velo:
- 8.103170219354682
- 8.27226190026767
sim_gnss_error_en:
- 0.1771105787391884
- 0.013726970508002041
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
