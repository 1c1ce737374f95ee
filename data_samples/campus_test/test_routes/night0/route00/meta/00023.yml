ublox_latitude: 34.6957767
ublox_longitude: 137.4185794
wit_EKF_rpy:
- -0.22994213436652225
- 0.17380253418679972
- 132.20181436641306
whill_local_position_xyz:
- 5.036890192280751
- 0.24007398809581232
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.32570736539774575
whill_steering: 0.38
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.688888888888889
- 7.7481481481481485
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 1.605691642849819e-05
- 0.0036115480893248687
- 0.30156714817981983
wit_linear_acceleration_xyz:
- -0.007645735561921914
- 0.2865298403633637
- 9.84616767246261
wit_magnetic_field_xyz:
- -9.7078522583618
- -32.42853896134128
- -31.501360113490513
sim_true_position_xy:
- -130.35463925995356
- 85.5850203181167
sim_true_heading: 2.3038086191121403
sim_true_latitude: 34.69577147963281
sim_true_longitude: 137.41857729891785
sim_true_wheel_angular_velo:
- 6.719268849794551
- 7.688247727588033
sim_gnss_error_en:
- 0.18947182578812977
- 0.5800072892049845
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
