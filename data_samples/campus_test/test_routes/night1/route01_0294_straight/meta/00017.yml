ublox_latitude: 34.6942648
ublox_longitude: 137.4206779
wit_EKF_rpy:
- 0.04694920809443494
- 0.15943460201522877
- -163.79568202808673
whill_local_position_xyz:
- 39.512417240122744
- 54.801335521921246
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.565306370267277
whill_steering: -0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.022222222222222
- 8.007407407407408
sim_time: 77.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002621855928657817
- -0.0014164294386610917
- -0.002744487179287908
wit_linear_acceleration_xyz:
- -0.005097514491402599
- 0.006140916114025901
- 9.817825149944271
wit_magnetic_field_xyz:
- -22.27896448398094
- -3.476782928212612
- -29.735790483358986
sim_true_position_xy:
- 62.4628822524182
- -80.51897563531504
sim_true_heading: -2.8413540771841466
sim_true_latitude: 34.69427417684793
sim_true_longitude: 137.42068171267408
sim_true_wheel_angular_velo:
- 8.027464603700539
- 8.025898622517236
sim_gnss_error_en:
- -0.3480894413125582
- -1.0358205625397834
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.96
sim_perturbation: ''
