ublox_latitude: 34.6946442
ublox_longitude: 137.4205533
wit_EKF_rpy:
- 0.15901685522664313
- 0.3148344523570589
- -160.29431736205842
whill_local_position_xyz:
- 39.03229707894216
- 11.602716670253331
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6002283390579335
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.096296296296297
sim_time: 42.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002281079741786556
- -0.001419889328624156
- -0.015600952201398925
wit_linear_acceleration_xyz:
- -0.020749979468907064
- 0.011225291927078098
- 9.842323228858367
wit_magnetic_field_xyz:
- -22.240190626530097
- -1.0635498364994405
- -31.0699865922212
sim_true_position_xy:
- 49.75701075271083
- -39.036022555042045
sim_true_heading: -2.802647317812698
sim_true_latitude: 34.69464811684663
sim_true_longitude: 137.42054304470423
sim_true_wheel_angular_velo:
- 8.1603242663137
- 8.1123222351492
sim_gnss_error_en:
- 0.9417427948460579
- -0.4321918473568852
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
