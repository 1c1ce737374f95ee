ublox_latitude: 34.6939625
ublox_longitude: 137.4206177
wit_EKF_rpy:
- 0.07551552357342406
- -0.0020606131697520386
- 102.04786573266091
whill_local_position_xyz:
- 57.13132777922628
- 85.9021379389583
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.14137822361438443
whill_steering: 0.08
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.392592592592592
sim_time: 117.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009561266677583008
- -0.001083915544608855
- 0.048247551930371335
wit_linear_acceleration_xyz:
- 0.01146311647194297
- 0.07337715044108789
- 9.787574063646595
wit_magnetic_field_xyz:
- 6.351127717605112
- -35.188537216047074
- -31.368679767370143
sim_true_position_xy:
- 56.75811926885677
- -115.49985377509807
sim_true_heading: 1.7685789943714632
sim_true_latitude: 34.69395884943908
sim_true_longitude: 137.42061944920113
sim_true_wheel_angular_velo:
- 8.212551454815596
- 8.374997396960074
sim_gnss_error_en:
- -0.1599184981543066
- 0.3997894456713703
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.08
- 1.0
sim_perturbation: ''
