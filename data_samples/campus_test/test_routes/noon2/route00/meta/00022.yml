ublox_latitude: 34.6957869
ublox_longitude: 137.4185811
wit_EKF_rpy:
- 0.11563707217432086
- 0.25875472429781227
- 128.73967804919837
whill_local_position_xyz:
- 4.857132220150281
- 0.1724377999843698
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.24933841061396772
whill_steering: 0.4
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.740740740740741
- 7.666666666666667
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00018736574786239158
- -0.002805699700337041
- 0.2866763029971478
wit_linear_acceleration_xyz:
- -0.021938827845991188
- 0.3312635409532911
- 9.778447290882463
wit_magnetic_field_xyz:
- -7.982983386579024
- -33.202689756890756
- -33.04472679045842
sim_true_position_xy:
- -130.22346596684397
- 85.71889159900513
sim_true_heading: 2.2263453481161832
sim_true_latitude: 34.695772686403586
sim_true_longitude: 137.41857873053317
sim_true_wheel_angular_velo:
- 6.715295402004045
- 7.6574117251092755
sim_gnss_error_en:
- 0.21932688539965575
- 1.5718981009547395
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
