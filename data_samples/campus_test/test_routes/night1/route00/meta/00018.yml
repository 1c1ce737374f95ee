ublox_latitude: 34.695785
ublox_longitude: 137.4185851
wit_EKF_rpy:
- 0.028981194058983254
- -0.05412177878737961
- 117.36322064263207
whill_local_position_xyz:
- 3.7771985363923606
- -0.012188088488269772
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06208019284453464
whill_steering: 0.26
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.985185185185186
- 7.481481481481482
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007879409634483987
- 0.0018064963124525529
- 0.14121354481235585
wit_linear_acceleration_xyz:
- 0.009294715143922576
- 0.15941402422134207
- 9.839804510040938
wit_magnetic_field_xyz:
- -2.2173794222187175
- -35.244478679870824
- -32.622813287754134
sim_true_position_xy:
- -129.30277404689787
- 86.31064685142454
sim_true_heading: 2.0412993614656108
sim_true_latitude: 34.695778020771705
sim_true_longitude: 137.4185887789489
sim_true_wheel_angular_velo:
- 6.99258430206803
- 7.454945887309703
sim_gnss_error_en:
- -0.3404334315214679
- 0.7781113846874803
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
