ublox_latitude: 34.6943217
ublox_longitude: 137.4206593
wit_EKF_rpy:
- -0.2993590679145568
- 0.03313203621903007
- -163.75137216868157
whill_local_position_xyz:
- 39.380239110011466
- 48.75444930246289
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5577767994874252
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.318518518518518
sim_time: 74.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0015711964701621663
- 0.00044331616424386875
- 0.025745007729299
wit_linear_acceleration_xyz:
- -0.005672355808744946
- -0.022701290618323617
- 9.809163956354089
wit_magnetic_field_xyz:
- -23.155658084628726
- -3.1459804451558258
- -30.676317735349247
sim_true_position_xy:
- 60.574269944384056
- -74.42397264647916
sim_true_heading: -2.853303033904643
sim_true_latitude: 34.69432911907754
sim_true_longitude: 137.42066110101462
sim_true_wheel_angular_velo:
- 8.164634711605075
- 8.240129832930933
sim_gnss_error_en:
- -0.16846323280143383
- -0.8239773668180699
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
