ublox_latitude: 34.6947256
ublox_longitude: 137.4204989
wit_EKF_rpy:
- 0.1926875112600735
- -0.13721657025432507
- 10.900040832626738
whill_local_position_xyz:
- 6.921478788770777
- 81.92693685892436
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5101151777182635
whill_steering: -0.26
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.488888888888889
- 7.9185185185185185
sim_time: 77.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0004360088080797099
- -0.0010687805544457394
- -0.1717515999384094
wit_linear_acceleration_xyz:
- -0.009828504740714297
- -0.1800471584539034
- 9.814538314367304
wit_magnetic_field_xyz:
- 41.70001189979568
- -7.474597749193397
- -32.306699346705614
sim_true_position_xy:
- 44.171353948235044
- -31.022279469782678
sim_true_heading: 0.20034221279813957
sim_true_latitude: 34.69472035529152
sim_true_longitude: 137.42048208363644
sim_true_wheel_angular_velo:
- 8.519828296731523
- 7.956551205208259
sim_gnss_error_en:
- 1.5433062785222564
- 0.5812291112963797
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.26
- 0.99
sim_perturbation: ''
