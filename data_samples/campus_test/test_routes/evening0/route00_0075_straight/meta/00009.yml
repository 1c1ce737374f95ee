ublox_latitude: 34.6941103
ublox_longitude: 137.4207166
wit_EKF_rpy:
- -0.02480361461526771
- -0.2342071507520614
- 19.769606499649655
whill_local_position_xyz:
- 10.10702956063758
- 12.356915861518097
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6327635496044226
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.162962962962963
sim_time: 21.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014502868767938503
- -0.0005410058009557116
- -0.03992601203632655
wit_linear_acceleration_xyz:
- 0.006739596348706673
- -0.05436058667252157
- 9.803273439057847
wit_magnetic_field_xyz:
- 41.215776165506256
- -11.66383536752565
- -31.56067536795285
sim_true_position_xy:
- 64.64941261883583
- -97.89625828186222
sim_true_heading: 0.29587683000150555
sim_true_latitude: 34.69411753286823
sim_true_longitude: 137.42070557488432
sim_true_wheel_angular_velo:
- 8.318332127612436
- 8.178870411004558
sim_gnss_error_en:
- 1.0076699601874333
- -0.7994030516914268
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
