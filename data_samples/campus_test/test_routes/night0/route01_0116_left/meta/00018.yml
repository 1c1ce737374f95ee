ublox_latitude: 34.6947454
ublox_longitude: 137.4205145
wit_EKF_rpy:
- 0.19674032500877597
- 0.14381853348302015
- 161.31172594715397
whill_local_position_xyz:
- 38.60140049241665
- 1.1044231276629086
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.9051336753639815
whill_steering: 0.4
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.118518518518519
- 7.481481481481482
sim_time: 33.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 1.5520912369757964e-05
- -0.0008511441059618538
- 0.3866027555061046
wit_linear_acceleration_xyz:
- 0.008621243822160497
- 0.42668477051926074
- 9.844955839370437
wit_magnetic_field_xyz:
- -20.624072520739208
- -21.451985589658875
- -30.987643186142538
sim_true_position_xy:
- 47.20059384879328
- -28.941417998398475
sim_true_heading: 2.7891296951624245
sim_true_latitude: 34.694739112640825
sim_true_longitude: 137.42051514470404
sim_true_wheel_angular_velo:
- 6.1293998336689395
- 7.368908704928287
sim_gnss_error_en:
- -0.05517740485302597
- 0.698757712493455
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.4
- 0.81
sim_perturbation: ''
