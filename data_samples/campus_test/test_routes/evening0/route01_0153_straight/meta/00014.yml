ublox_latitude: 34.69465
ublox_longitude: 137.420555
wit_EKF_rpy:
- 0.16112977917726432
- 0.08711259708854796
- -160.52436909725108
whill_local_position_xyz:
- 39.05992445228101
- 10.688107182439742
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.596703232283192
whill_steering: -0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.177777777777779
sim_time: 41.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0018706317289559067
- -0.003676362073250679
- 0.021707386809252487
wit_linear_acceleration_xyz:
- -0.00382392703396265
- 0.05721853319744672
- 9.823040960963645
wit_magnetic_field_xyz:
- -22.727431903384844
- -1.9073726594897817
- -30.904748630695895
sim_true_position_xy:
- 49.451920018068485
- -38.17290135093138
sim_true_heading: -2.8059928968420715
sim_true_latitude: 34.69465589728461
sim_true_longitude: 137.42053971501474
sim_true_wheel_angular_velo:
- 8.130918534296827
- 8.207426257955664
sim_gnss_error_en:
- 1.4019862918580386
- -0.6493482437967123
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.97
sim_perturbation: ''
