ublox_latitude: 34.6947505
ublox_longitude: 137.4205485
wit_EKF_rpy:
- 0.04746099000702969
- 0.081289945824472
- 109.43918497785435
whill_local_position_xyz:
- 34.56222951840921
- -0.11082707363588239
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.005654212286992476
whill_steering: 0.05
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.688888888888889
- 6.577777777777778
sim_time: 31.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004603333680681845
- -0.0016871623763586917
- -0.01790909382341543
wit_linear_acceleration_xyz:
- -0.024937143046436083
- -0.01093057138019355
- 9.74502401204292
wit_magnetic_field_xyz:
- 2.4121524397783496
- -35.70280998301909
- -32.3801513202904
sim_true_position_xy:
- 50.36263179773102
- -26.750714441834997
sim_true_heading: 1.8845991949035108
sim_true_latitude: 34.69475886012273
sim_true_longitude: 137.42054965514416
sim_true_wheel_angular_velo:
- 6.683683715931029
- 6.627355255237825
sim_gnss_error_en:
- -0.10419081557713622
- -0.9306286868772107
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.79
sim_perturbation: ''
