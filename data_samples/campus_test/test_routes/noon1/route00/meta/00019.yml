ublox_latitude: 34.6957698
ublox_longitude: 137.4185952
wit_EKF_rpy:
- 0.3224054444208233
- -0.03843083084356113
- 120.6256751923115
whill_local_position_xyz:
- 4.038660223077468
- 0.08414992518798776
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11298557300534019
whill_steering: 0.3
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.866666666666667
- 7.4
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003838906287458474
- -0.00012881219193740636
- 0.16955802934998773
wit_linear_acceleration_xyz:
- -0.015637485848844477
- 0.23534089459256516
- 9.816898713484997
wit_magnetic_field_xyz:
- -3.9967339533545454
- -34.356825957519945
- -32.249545866756705
sim_true_position_xy:
- -129.52048954343513
- 86.11157829501495
sim_true_heading: 2.0925086970311844
sim_true_latitude: 34.69577622628318
sim_true_longitude: 137.41858640281464
sim_true_wheel_angular_velo:
- 6.887854000468202
- 7.437099129360103
sim_gnss_error_en:
- 0.810089920940233
- -0.714577948494084
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
