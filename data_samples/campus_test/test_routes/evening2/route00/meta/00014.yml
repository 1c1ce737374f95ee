ublox_latitude: 34.6957976
ublox_longitude: 137.4186046
wit_EKF_rpy:
- 0.10557503672874673
- 0.16474977292579157
- 114.0713046091415
whill_local_position_xyz:
- 2.6812490839487637
- 0.01574056760577196
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.01798573163712627
whill_steering: 0.05
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.007407407407408
- 7.192592592592593
sim_time: 3.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013836579926918662
- -0.0008599296428169079
- 0.016838996714886926
wit_linear_acceleration_xyz:
- 0.005042768479007465
- 0.03822807834641531
- 9.838694878448868
wit_magnetic_field_xyz:
- -0.783955169900995
- -36.458807545533524
- -32.232196767695214
sim_true_position_xy:
- -128.3025343549027
- 86.71531508411935
sim_true_heading: 1.9959165217746238
sim_true_latitude: 34.69578166869297
sim_true_longitude: 137.41859969558527
sim_true_wheel_angular_velo:
- 7.098853749012316
- 7.163257145939214
sim_gnss_error_en:
- 0.4489016133126977
- 1.7715121577487178
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
