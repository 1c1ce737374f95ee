ublox_latitude: 34.6947515
ublox_longitude: 137.4205419
wit_EKF_rpy:
- 0.1563630888781624
- 0.17998283642228735
- 113.92216201447995
whill_local_position_xyz:
- 36.22485404001505
- 0.12903375188702637
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1062967787919155
whill_steering: 0.31
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.348148148148148
- 6.888888888888889
sim_time: 31.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0036388245055502025
- -0.0018377001871362642
- 0.17806623462743001
wit_linear_acceleration_xyz:
- -0.030885296087758828
- 0.20587341634201192
- 9.831963645408436
wit_magnetic_field_xyz:
- -0.2461649123600661
- -35.13887203490046
- -31.976676926126252
sim_true_position_xy:
- 48.93447023207532
- -27.25790591087373
sim_true_heading: 1.9867417189427377
sim_true_latitude: 34.6947542882221
sim_true_longitude: 137.42053406823374
sim_true_wheel_angular_velo:
- 6.326013622836563
- 6.91159170060093
sim_gnss_error_en:
- 0.718860428557222
- -0.3137364124927023
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.31
- 0.79
sim_perturbation: ''
