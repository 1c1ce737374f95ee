ublox_latitude: 34.6957628
ublox_longitude: 137.4185876
wit_EKF_rpy:
- -0.008761017347144523
- -0.2855531824897391
- 121.56503669519698
whill_local_position_xyz:
- 4.304649236543071
- 0.1522133834975796
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1588775529050342
whill_steering: 0.32
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.9185185185185185
- 7.525925925925926
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00023443607248801752
- -0.0008211028818596694
- 0.19814805161827467
wit_linear_acceleration_xyz:
- -0.00658870795431054
- 0.210638756394912
- 9.825036503599723
wit_magnetic_field_xyz:
- -4.350803253718013
- -35.073276133422056
- -31.67013870172675
sim_true_position_xy:
- -129.7279761197436
- 85.95388078211586
sim_true_heading: 2.136298754682408
sim_true_latitude: 34.695774804726334
sim_true_longitude: 137.41858413831346
sim_true_wheel_angular_velo:
- 6.91784250825959
- 7.553540663011585
sim_gnss_error_en:
- 0.321330840790612
- -1.326872170629776
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
