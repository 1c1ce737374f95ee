ublox_latitude: 34.6947127
ublox_longitude: 137.4204846
wit_EKF_rpy:
- -0.02584824282075671
- -0.02344035759710403
- 10.964375255026901
whill_local_position_xyz:
- 6.210953878786826
- 82.24829481696743
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5315329588712814
whill_steering: -0.23
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.466666666666667
- 8.125925925925927
sim_time: 77.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008082188294999137
- 0.001240843743852622
- -0.12419266170304881
wit_linear_acceleration_xyz:
- 0.03734925362528863
- -0.15791440899182368
- 9.816200387911955
wit_magnetic_field_xyz:
- 41.849467028325385
- -7.427197801380787
- -32.59449273238968
sim_true_position_xy:
- 44.21889459055499
- -31.042945498521167
sim_true_heading: 0.20507021686129878
sim_true_latitude: 34.69472016899995
sim_true_longitude: 137.42048260249123
sim_true_wheel_angular_velo:
- 8.485096274332424
- 8.083269827805642
sim_gnss_error_en:
- 0.1840309407163656
- -0.8250810904648258
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.23
- 1.0
sim_perturbation: ''
