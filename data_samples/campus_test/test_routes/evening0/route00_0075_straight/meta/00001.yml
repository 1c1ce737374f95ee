ublox_latitude: 34.694086
ublox_longitude: 137.4207225
wit_EKF_rpy:
- -0.12155606344372609
- -0.04317936843286654
- 21.90746841895299
whill_local_position_xyz:
- 10.341437478568427
- 9.896310424279068
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6729804268586888
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.318518518518518
sim_time: 19.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0028482458842513858
- -0.0020536596360395836
- 0.030431632956260134
wit_linear_acceleration_xyz:
- -0.0037215689398740794
- 0.01623197622131939
- 9.80534364726241
wit_magnetic_field_xyz:
- 40.855175351943046
- -12.742725117981392
- -31.74909191108658
sim_true_position_xy:
- 65.44738602133755
- -100.2360250185594
sim_true_heading: 0.3356350989928343
sim_true_latitude: 34.69409644148416
sim_true_longitude: 137.42071428367615
sim_true_wheel_angular_velo:
- 8.209618947907124
- 8.29811313001216
sim_gnss_error_en:
- 0.7511066612228187
- -1.1618432708718123
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
