ublox_latitude: 34.694056
ublox_longitude: 137.4207328
wit_EKF_rpy:
- -0.1068519922341299
- -0.058490125925706
- 15.449779303364279
whill_local_position_xyz:
- 10.453737944836536
- 6.491429468145438
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5669375727797847
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.318518518518518
- 8.222222222222223
sim_time: 16.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009181550231710557
- -0.0018307364293826095
- -0.03579329645049102
wit_linear_acceleration_xyz:
- 0.021127907822362766
- -0.06333681289343938
- 9.812237011317576
wit_magnetic_field_xyz:
- 42.04595633620274
- -9.090256621462466
- -31.66218662831047
sim_true_position_xy:
- 66.34357095514288
- -103.52221414662796
sim_true_heading: 0.22908996025970163
sim_true_latitude: 34.69406681876813
sim_true_longitude: 137.42072406425598
sim_true_wheel_angular_velo:
- 8.340610817302826
- 8.22401240598457
sim_gnss_error_en:
- 0.8001330538246361
- -1.198771035998643
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
