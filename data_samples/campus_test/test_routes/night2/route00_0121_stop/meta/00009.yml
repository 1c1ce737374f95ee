ublox_latitude: 34.6942165
ublox_longitude: 137.4206612
wit_EKF_rpy:
- 0.07666470732150318
- 0.38296978509742835
- 16.06464190715447
whill_local_position_xyz:
- 9.342047542112866
- 24.58142339724963
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6366149699881285
whill_steering: 0.0
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 5.533333333333333
- 5.496296296296297
sim_time: 32.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008844321349718896
- -0.002761609951574033
- 0.005893681300399743
wit_linear_acceleration_xyz:
- 0.5345099531323904
- 0.016464708655223616
- 9.797754788957443
wit_magnetic_field_xyz:
- 40.9604634670184
- -9.775639541953199
- -32.39058318410574
sim_true_position_xy:
- 61.071364572276856
- -86.16665755465039
sim_true_heading: 0.29941329880283885
sim_true_latitude: 34.69422326709665
sim_true_longitude: 137.4206665254029
sim_true_wheel_angular_velo:
- 5.499870407708227
- 5.514880857493162
sim_gnss_error_en:
- -0.48420858502736586
- -0.7523349275038158
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.97
sim_perturbation: ''
