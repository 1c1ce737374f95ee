ublox_latitude: 34.6940612
ublox_longitude: 137.4207308
wit_EKF_rpy:
- 0.05977427692030432
- -0.03162626914558729
- 15.185306769601652
whill_local_position_xyz:
- 10.459373851261448
- 7.111985836624692
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.56013733832592
whill_steering: 0.07
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.25925925925926
sim_time: 16.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001740326825178884
- 0.00033765276853068
- 0.008704779679906674
wit_linear_acceleration_xyz:
- -0.005690991027420539
- 0.02042501448186937
- 9.81936260899464
wit_magnetic_field_xyz:
- 41.646485485483765
- -9.948295924558249
- -31.60448000813886
sim_true_position_xy:
- 66.20580347246772
- -102.91731130355434
sim_true_heading: 0.22246268732937757
sim_true_latitude: 34.69407227154608
sim_true_longitude: 137.42072256072873
sim_true_wheel_angular_velo:
- 8.251335713045924
- 8.276749424022734
sim_gnss_error_en:
- 0.7576054703075048
- -1.233610913732538
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 0.99
sim_perturbation: ''
