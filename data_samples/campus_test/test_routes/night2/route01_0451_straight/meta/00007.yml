ublox_latitude: 34.6939721
ublox_longitude: 137.4206565
wit_EKF_rpy:
- -0.04090832011645115
- -0.06460987648458896
- 107.62838834820633
whill_local_position_xyz:
- 53.149549758079246
- 86.4114890018145
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.046304116123343515
whill_steering: -0.09
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.237037037037037
sim_time: 114.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017128558662629517
- -0.0016951439472207694
- -0.037808454346011086
wit_linear_acceleration_xyz:
- 0.03327529613407261
- -0.05334377690630268
- 9.801814991764454
wit_magnetic_field_xyz:
- 3.1998328656839816
- -35.58689461442812
- -31.54857575094245
sim_true_position_xy:
- 60.682894254755524
- -114.65893273598465
sim_true_heading: 1.8618959500728893
sim_true_latitude: 34.6939664295192
sim_true_longitude: 137.42066228363944
sim_true_wheel_angular_velo:
- 8.332709027202663
- 8.210797872272853
sim_gnss_error_en:
- -0.5320922130548488
- 0.6266656283722815
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.09
- 0.99
sim_perturbation: ''
