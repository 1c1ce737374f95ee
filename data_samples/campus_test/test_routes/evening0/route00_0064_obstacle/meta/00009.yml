ublox_latitude: 34.6940792
ublox_longitude: 137.4207266
wit_EKF_rpy:
- 0.105989109941567
- 0.056193184604801126
- 19.761303972362082
whill_local_position_xyz:
- 10.421771911075439
- 8.970982620586028
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6364291378739233
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 8.377777777777778
sim_time: 18.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002691473701525134
- -0.0028573644102100923
- 0.07026157725983691
wit_linear_acceleration_xyz:
- 0.0015015851132475075
- 0.1046652946482822
- 9.798059463852049
wit_magnetic_field_xyz:
- 41.16891943347517
- -11.602467978061359
- -32.13857449224074
sim_true_position_xy:
- 65.7395445678438
- -101.11782379564455
sim_true_heading: 0.29892368482662546
sim_true_latitude: 34.694088492676485
sim_true_longitude: 137.4207174721853
sim_true_wheel_angular_velo:
- 8.154682939693648
- 8.372304664018467
sim_gnss_error_en:
- 0.8377804299398455
- -1.0320810709701664
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
