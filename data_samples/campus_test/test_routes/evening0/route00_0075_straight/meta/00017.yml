ublox_latitude: 34.6941268
ublox_longitude: 137.4207083
wit_EKF_rpy:
- 0.01406591971506738
- 0.03472382044322435
- 18.800073271506786
whill_local_position_xyz:
- 10.012610189652783
- 14.831537669576543
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6134830658988695
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.318518518518518
sim_time: 23.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015993403264297594
- -0.0016171072560679691
- 0.036355679841405086
wit_linear_acceleration_xyz:
- 0.005154173994183136
- 0.04651251690142079
- 9.829197916494515
wit_magnetic_field_xyz:
- 41.25950337160556
- -11.44454324709206
- -31.458201969957837
sim_true_position_xy:
- 63.98351952337838
- -95.5102689429385
sim_true_heading: 0.2768091263740171
sim_true_latitude: 34.69413904090724
sim_true_longitude: 137.4206983075984
sim_true_wheel_angular_velo:
- 8.203636183156467
- 8.312535552561872
sim_gnss_error_en:
- 0.9114390515323122
- -1.354234609329842
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
