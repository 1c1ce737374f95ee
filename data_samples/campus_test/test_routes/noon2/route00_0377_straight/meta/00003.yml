ublox_latitude: 34.6948224
ublox_longitude: 137.4206718
wit_EKF_rpy:
- 0.09382043850899795
- -0.1408068017709596
- -72.76033236457044
whill_local_position_xyz:
- 23.10917961223698
- 89.27758202223546
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11414339764597588
whill_steering: 0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.088888888888889
- 8.081481481481482
sim_time: 95.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015435025928779312
- -0.003088330728852114
- -0.013536852811601857
wit_linear_acceleration_xyz:
- -0.04258247928690383
- 0.0010950041676343215
- 9.800078153038433
wit_magnetic_field_xyz:
- 15.469799724818804
- 21.980256757862563
- -32.32322462610335
sim_true_position_xy:
- 60.36250688665071
- -20.32619025240599
sim_true_heading: -1.25111258251333
sim_true_latitude: 34.69481677209228
sim_true_longitude: 137.42065879371967
sim_true_wheel_angular_velo:
- 8.106943943206849
- 8.071425760011385
sim_gnss_error_en:
- 1.1925156680370383
- 0.6279111945481741
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.96
sim_perturbation: ''
