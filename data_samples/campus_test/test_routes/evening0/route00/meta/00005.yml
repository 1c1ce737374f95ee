ublox_latitude: 34.6957772
ublox_longitude: 137.4186233
wit_EKF_rpy:
- 0.05017906951625236
- 0.03524010880468162
- 113.20202215893063
whill_local_position_xyz:
- 0.4516251582361172
- 0.0031503273842247693
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.012185095803017262
whill_steering: 0.01
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 5.066666666666666
- 5.103703703703704
sim_time: 1.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001043325849935547
- -0.0006291509245157942
- 0.016529082577207678
wit_linear_acceleration_xyz:
- 0.5384069921477092
- 0.020606226999208756
- 9.816097936871879
wit_magnetic_field_xyz:
- -0.09851256006099846
- -36.49095923861493
- -31.865382900196305
sim_true_position_xy:
- -126.25575478134496
- 87.61185803859539
sim_true_heading: 1.989917055362902
sim_true_latitude: 34.69578975064257
sim_true_longitude: 137.4186220341719
sim_true_wheel_angular_velo:
- 5.062960995773525
- 5.106028213562926
sim_gnss_error_en:
- 0.11813908014042818
- -1.3968542843944287
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
