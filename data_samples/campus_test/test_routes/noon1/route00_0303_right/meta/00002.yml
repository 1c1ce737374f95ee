ublox_latitude: 34.6947076
ublox_longitude: 137.4205045
wit_EKF_rpy:
- 0.3493415227401708
- 0.2106797495785979
- 17.757256982809466
whill_local_position_xyz:
- 6.959533205648989
- 80.06962447505887
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.629986462809339
whill_steering: -0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.266666666666667
sim_time: 76.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00035803969181593667
- 0.00012459504034427655
- -0.00889207701015539
wit_linear_acceleration_xyz:
- -0.03620056441577216
- 0.047291282717967634
- 9.844760400772456
wit_magnetic_field_xyz:
- 41.11008568011027
- -10.63668869619363
- -32.50978134815323
sim_true_position_xy:
- 44.68842305800459
- -32.813889550757686
sim_true_heading: 0.31938029621311514
sim_true_latitude: 34.69470420517981
sim_true_longitude: 137.42048772680448
sim_true_wheel_angular_velo:
- 8.328948072524419
- 8.290801202787955
sim_gnss_error_en:
- 1.537792608620512
- 0.37163619950395316
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 1.0
sim_perturbation: ''
