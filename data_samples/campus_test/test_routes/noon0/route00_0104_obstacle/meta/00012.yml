ublox_latitude: 34.6942041
ublox_longitude: 137.4206797
wit_EKF_rpy:
- 0.005559361809813534
- 0.007493072960578373
- 19.09801368617367
whill_local_position_xyz:
- 9.416998162649218
- 21.92317156310562
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.655328216308062
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.148148148148149
sim_time: 29.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005628193971639786
- -0.0010638170175982376
- -0.013877699444453358
wit_linear_acceleration_xyz:
- 0.00982933493256416
- -0.016851233111431718
- 9.801100954673375
wit_magnetic_field_xyz:
- 40.69431787505582
- -10.953824886092777
- -31.55645469019532
sim_true_position_xy:
- 61.82204241288441
- -88.700642178544
sim_true_heading: 0.3142264903535241
sim_true_latitude: 34.69420042498248
sim_true_longitude: 137.42067471802363
sim_true_wheel_angular_velo:
- 8.208372226131695
- 8.157712320979718
sim_gnss_error_en:
- 0.4563742362308694
- 0.4023490819937289
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
