ublox_latitude: 34.6957724
ublox_longitude: 137.4185993
wit_EKF_rpy:
- -0.11614955916079166
- -0.05493425518942261
- 115.51948510236207
whill_local_position_xyz:
- 3.2047232899888707
- 0.017708190435365482
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.02933191020695207
whill_steering: 0.13
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.066666666666667
- 7.251851851851852
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003036774824003459
- 0.0025008927874452433
- 0.0593594610945425
wit_linear_acceleration_xyz:
- 0.03165569950828602
- 0.041976703662791194
- 9.838982189691828
wit_magnetic_field_xyz:
- -1.39637057709402
- -35.98535192188351
- -32.74709552834492
sim_true_position_xy:
- -128.77887867241247
- 86.50645774097326
sim_true_heading: 2.0076485834448574
sim_true_latitude: 34.69577978593321
sim_true_longitude: 137.418594496756
sim_true_wheel_angular_velo:
- 7.090768772079672
- 7.27926784009866
sim_gnss_error_en:
- 0.44370831390799903
- -0.8164289552632423
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
