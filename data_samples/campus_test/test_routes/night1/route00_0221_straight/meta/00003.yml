ublox_latitude: 34.694482
ublox_longitude: 137.4205651
wit_EKF_rpy:
- -0.150577226152172
- 0.03389142354290624
- 16.309440220416995
whill_local_position_xyz:
- 7.668549873698028
- 55.63607703592168
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6306910779400576
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.28888888888889
sim_time: 56.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015324351744347693
- 0.003107699287377912
- 0.0270405865772397
wit_linear_acceleration_xyz:
- -0.005820423352435064
- 0.0082720090553558
- 9.839790356040405
wit_magnetic_field_xyz:
- 41.36250729375884
- -10.290112369782024
- -32.74958183190649
sim_true_position_xy:
- 52.01931537711379
- -56.48941338591246
sim_true_heading: 0.3007025512475807
sim_true_latitude: 34.694490786838756
sim_true_longitude: 137.42056773427203
sim_true_wheel_angular_velo:
- 8.167051820024973
- 8.255186256771358
sim_gnss_error_en:
- -0.24030285054682232
- -0.9760580089389055
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
