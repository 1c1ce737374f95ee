ublox_latitude: 34.6941128
ublox_longitude: 137.4207173
wit_EKF_rpy:
- 0.02293818837528475
- 0.06240399509393851
- 18.67855134229481
whill_local_position_xyz:
- 10.074914839328956
- 12.974794595906104
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6135493429382375
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.200000000000001
sim_time: 21.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015475660699997011
- -0.00191279279675581
- -0.03129044319743344
wit_linear_acceleration_xyz:
- -0.010685673239357978
- -0.035622255679682
- 9.810969406552383
wit_magnetic_field_xyz:
- 41.186212061222896
- -11.613802744198864
- -31.60182366594857
sim_true_position_xy:
- 64.4749734028064
- -97.30269053784994
sim_true_heading: 0.2767247739518117
sim_true_latitude: 34.69412288347036
sim_true_longitude: 137.42070367112376
sim_true_wheel_angular_velo:
- 8.30138415631871
- 8.19740007197587
sim_gnss_error_en:
- 1.2493139937770374
- -1.1232282337378825
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
