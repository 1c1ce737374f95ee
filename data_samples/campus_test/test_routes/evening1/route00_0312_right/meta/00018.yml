ublox_latitude: 34.6947367
ublox_longitude: 137.4204887
wit_EKF_rpy:
- -0.0024559187445980335
- 0.1355143908668674
- -22.601468136092727
whill_local_position_xyz:
- 6.685352316648536
- 84.96313225330347
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.9165447118566535
whill_steering: -0.18
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.511111111111111
- 7.785185185185186
sim_time: 82.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002423266338942967
- 0.002298564769029132
- -0.22959952888549492
wit_linear_acceleration_xyz:
- -0.03430540978048571
- -0.28377368904081923
- 9.80658168301641
wit_magnetic_field_xyz:
- 37.329576954231094
- 9.111658640312713
- -31.857597774588616
sim_true_position_xy:
- 44.49059385762688
- -27.78880094735406
sim_true_heading: -0.42276996428614444
sim_true_latitude: 34.694749502784255
sim_true_longitude: 137.42048556797283
sim_true_wheel_angular_velo:
- 8.535485976950874
- 7.802140496543709
sim_gnss_error_en:
- 0.2890077075257499
- -1.4228964011630525
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.18
- 0.98
sim_perturbation: ''
