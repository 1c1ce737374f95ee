ublox_latitude: 34.6946702
ublox_longitude: 137.4205311
wit_EKF_rpy:
- 0.16274435442689178
- 0.26657053544916026
- -163.88891542567674
whill_local_position_xyz:
- 38.939234415258944
- 7.990222324733802
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5039874606331998
whill_steering: 0.07
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.333333333333334
sim_time: 41.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0036706450003412398
- -0.0016431926676884773
- 0.053452627984559936
wit_linear_acceleration_xyz:
- -0.034400709771845214
- 0.09262896835351843
- 9.78204855227531
wit_magnetic_field_xyz:
- -23.419627942493264
- -3.9478239794618477
- -31.658715200499284
sim_true_position_xy:
- 48.751017294382805
- -35.847567684539506
sim_true_heading: -2.88702106818653
sim_true_latitude: 34.69467685854578
sim_true_longitude: 137.4205320655425
sim_true_wheel_angular_velo:
- 8.20841761020626
- 8.383742247702068
sim_gnss_error_en:
- -0.08419223393061415
- -0.7422869544403855
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 0.99
sim_perturbation: ''
