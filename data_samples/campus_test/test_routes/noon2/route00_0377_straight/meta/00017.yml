ublox_latitude: 34.6948381
ublox_longitude: 137.4207123
wit_EKF_rpy:
- 0.13925137927239792
- 0.2919604742575154
- -74.08137794482279
whill_local_position_xyz:
- 27.33074385639626
- 89.71995175087272
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09755699346189214
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.170370370370371
sim_time: 98.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00019838376333351608
- -0.0028461359375675475
- -0.0007830912938384226
wit_linear_acceleration_xyz:
- -0.038746932692490396
- 0.024234986329621972
- 9.784277580616761
wit_magnetic_field_xyz:
- 15.030880233020424
- 22.293767906461465
- -31.76176866319144
sim_true_position_xy:
- 64.40228139836536
- -19.036696862317434
sim_true_heading: -1.2693542960654751
sim_true_latitude: 34.69482839571056
sim_true_longitude: 137.4207028837376
sim_true_wheel_angular_velo:
- 8.153908786725774
- 8.162346409141744
sim_gnss_error_en:
- 0.8616053011631419
- 1.0755038136724253
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
