ublox_latitude: 34.6947405
ublox_longitude: 137.4204849
wit_EKF_rpy:
- -0.04652510094024459
- -0.004725425558138726
- -25.6717748733367
whill_local_position_xyz:
- 7.312699637899661
- 85.40324429068383
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.8911119026377515
whill_steering: -0.18
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.614814814814816
- 7.933333333333334
sim_time: 80.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00210450671672937
- 0.0022845331479569393
- -0.22863195093882654
wit_linear_acceleration_xyz:
- 0.023036492203702175
- -0.29069770242438453
- 9.873019321076045
wit_magnetic_field_xyz:
- 37.85160522518997
- 10.636763215763235
- -32.238184278740135
sim_true_position_xy:
- 44.52219185544948
- -27.719267548914967
sim_true_heading: -0.4343809451758549
sim_true_latitude: 34.69475012957696
sim_true_longitude: 137.42048591283537
sim_true_wheel_angular_velo:
- 8.627464921274903
- 7.90271133894627
sim_gnss_error_en:
- -0.09637681518745349
- -1.0665426045773678
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.18
- 0.99
sim_perturbation: ''
