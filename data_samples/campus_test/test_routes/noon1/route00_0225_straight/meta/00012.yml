ublox_latitude: 34.6945216
ublox_longitude: 137.4205715
wit_EKF_rpy:
- 0.2908294336039316
- -0.2966935614964447
- 16.122939523408473
whill_local_position_xyz:
- 7.858596004705832
- 59.142697248167295
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.606611343772406
whill_steering: 0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.244444444444445
sim_time: 59.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0002009947290405543
- -0.002021660450484492
- -0.012556315706447687
wit_linear_acceleration_xyz:
- 0.00651330198984261
- 0.03274147075839075
- 9.840456532412666
wit_magnetic_field_xyz:
- 41.56645280811255
- -9.533100754781675
- -31.42490652538076
sim_true_position_xy:
- 50.90554016740254
- -52.88976808234828
sim_true_heading: 0.29014168682619124
sim_true_latitude: 34.69452323513536
sim_true_longitude: 137.42055557884328
sim_true_wheel_angular_velo:
- 8.322093980231411
- 8.27988636055853
sim_gnss_error_en:
- 1.4616870394116894
- -0.17850309730460723
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 1.0
sim_perturbation: ''
