ublox_latitude: 34.6947465
ublox_longitude: 137.4205422
wit_EKF_rpy:
- 0.20208928573047413
- 0.17379609839902732
- 110.35976107689467
whill_local_position_xyz:
- 35.30471753083842
- -0.11297136385257661
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.010272241710400289
whill_steering: 0.18
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.518518518518519
- 6.681481481481482
sim_time: 32.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003938640875341216
- -0.0014385339753958146
- 0.0668677971794001
wit_linear_acceleration_xyz:
- -0.018480974398943643
- 0.09943878524229022
- 9.755603697356534
wit_magnetic_field_xyz:
- 1.9312384572667864
- -35.694365309981684
- -32.3198517803582
sim_true_position_xy:
- 49.653878318072685
- -26.982913831913926
sim_true_heading: 1.9007141280299997
sim_true_latitude: 34.69475676704522
sim_true_longitude: 137.42054191983186
sim_true_wheel_angular_velo:
- 6.52354901172069
- 6.741274241019542
sim_gnss_error_en:
- 0.02124023226903246
- -1.1427244173197055
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.18
- 0.81
sim_perturbation: ''
