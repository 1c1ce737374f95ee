ublox_latitude: 34.6939663
ublox_longitude: 137.4206218
wit_EKF_rpy:
- 0.13945148461471138
- -0.31684775913907826
- 104.61846742238771
whill_local_position_xyz:
- 54.40803962781056
- 87.32947300274421
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.04997940464156296
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.318518518518518
- 8.362962962962964
sim_time: 114.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002300941149051
- 0.00045100118194599324
- 0.038912565519637496
wit_linear_acceleration_xyz:
- -0.0013774631231207903
- 0.07230033896312626
- 9.796929633942943
wit_magnetic_field_xyz:
- 5.392297364800208
- -35.35098218424314
- -31.773396607140228
sim_true_position_xy:
- 57.084374371989874
- -115.41973253219996
sim_true_heading: 1.812453160020933
sim_true_latitude: 34.69395957165698
sim_true_longitude: 137.42062300990352
sim_true_wheel_angular_velo:
- 8.247257822218932
- 8.375708214233022
sim_gnss_error_en:
- -0.1138546835207006
- 0.7517866818698132
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
