ublox_latitude: 34.6944978
ublox_longitude: 137.4205583
wit_EKF_rpy:
- -0.18748827013140282
- 0.16477074045315512
- 17.609633524638728
whill_local_position_xyz:
- 7.475567907240605
- 58.10653501050739
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.652887850421931
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.318518518518518
- 8.340740740740742
sim_time: 58.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005156616825479836
- 0.001695726962159167
- -0.012143224554203386
wit_linear_acceleration_xyz:
- 0.005012024659647235
- -0.046536210984917045
- 9.848097373100359
wit_magnetic_field_xyz:
- 41.409639440459024
- -10.588480573955263
- -32.88773857818677
sim_true_position_xy:
- 51.24350043790164
- -54.13916772798212
sim_true_heading: 0.3230446673032268
sim_true_latitude: 34.694511972669886
sim_true_longitude: 137.42055926723788
sim_true_wheel_angular_velo:
- 8.336848437300253
- 8.292491588416524
sim_gnss_error_en:
- -0.08652127392837508
- -1.5724379753860063
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
