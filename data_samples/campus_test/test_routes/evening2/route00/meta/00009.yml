ublox_latitude: 34.6958014
ublox_longitude: 137.418618
wit_EKF_rpy:
- 0.20343448677354567
- -0.1978498038203586
- 113.30920641643571
whill_local_position_xyz:
- 1.3747200527395376
- 0.001904505656145793
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.004518984136283192
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.681481481481482
- 6.807407407407408
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006351770600185384
- -0.0016899355139452436
- 0.004016746381834533
wit_linear_acceleration_xyz:
- 0.11168237016240969
- 0.040591946020769806
- 9.81840793461585
wit_magnetic_field_xyz:
- -0.10179081866814463
- -35.46394511171395
- -31.03769288907174
sim_true_position_xy:
- -127.10379213187649
- 87.24746666348388
sim_true_heading: 1.9824582228588765
sim_true_latitude: 34.69578646580935
sim_true_longitude: 137.41861277867645
sim_true_wheel_angular_velo:
- 6.758638001006409
- 6.7881523254839555
sim_gnss_error_en:
- 0.4792462646137568
- 1.6606723569444735
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
