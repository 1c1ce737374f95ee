ublox_latitude: 34.6946334
ublox_longitude: 137.4205597
wit_EKF_rpy:
- 0.1583729050340075
- 0.07310592662084692
- -160.9719999640364
whill_local_position_xyz:
- 39.0174845766057
- 12.215923023547006
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5882014520929475
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.125925925925927
sim_time: 43.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0027249975777891935
- -0.0019741604081246152
- -0.03516985343939439
wit_linear_acceleration_xyz:
- 0.020779136487858604
- -0.013113559474809001
- 9.839138759950334
wit_magnetic_field_xyz:
- -22.83141204541954
- -1.536724468935293
- -31.157004642911946
sim_true_position_xy:
- 49.95777043331138
- -39.61517507403762
sim_true_heading: -2.814621950051017
sim_true_latitude: 34.69464289618917
sim_true_longitude: 137.4205452357478
sim_true_wheel_angular_velo:
- 8.252664951365718
- 8.148527625472244
sim_gnss_error_en:
- 1.3249181710092859
- -1.053987470575398
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
