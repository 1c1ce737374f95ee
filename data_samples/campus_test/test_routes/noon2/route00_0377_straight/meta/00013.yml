ublox_latitude: 34.6948296
ublox_longitude: 137.4207061
wit_EKF_rpy:
- 0.23284001690606998
- 0.45220244526054776
- -73.88137178349946
whill_local_position_xyz:
- 26.113720130721187
- 89.6006106925867
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09881906424572068
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.118518518518519
sim_time: 97.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.000962300239205787
- -0.0024238859637995373
- -0.006459537998710718
wit_linear_acceleration_xyz:
- -0.032943739561385785
- 0.03342098751938331
- 9.805094368730517
wit_magnetic_field_xyz:
- 14.676360565780554
- 22.613285856582785
- -31.765245419022822
sim_true_position_xy:
- 63.23578253143377
- -19.399780790208062
sim_true_heading: -1.267823529541493
sim_true_latitude: 34.694825122840285
sim_true_longitude: 137.42069015259182
sim_true_wheel_angular_velo:
- 8.127986551742627
- 8.11492675269737
sim_gnss_error_en:
- 1.4620772174282317
- 0.49184976032232947
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
