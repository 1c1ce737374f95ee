ublox_latitude: 34.6942745
ublox_longitude: 137.4206961
wit_EKF_rpy:
- -0.006300791779717366
- -0.033440340320650234
- -163.172454277407
whill_local_position_xyz:
- 39.49527818381927
- 54.044726768395044
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5342122108921301
whill_steering: 0.01
whill_throttle: 0.36
whill_LR_wheel_angular_velo:
- 3.8444444444444446
- 3.7703703703703706
sim_time: 77.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007824252778692103
- -0.002608458237416382
- -0.005907919246896309
wit_linear_acceleration_xyz:
- -0.2831860372618134
- -0.003968210540467053
- 9.771111394515394
wit_magnetic_field_xyz:
- -22.437039788795623
- -3.061846820804241
- -31.13259160676543
sim_true_position_xy:
- 62.230710912764806
- -79.63849353548855
sim_true_heading: -2.8718556544535896
sim_true_latitude: 34.694282113781874
sim_true_longitude: 137.42067917884776
sim_true_wheel_angular_velo:
- 3.8116935744352545
- 3.79946933868891
sim_gnss_error_en:
- 1.5497227802843099
- -0.8452722350461942
sim_target_speed: 0.4921909915129295
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.36
sim_perturbation: ''
