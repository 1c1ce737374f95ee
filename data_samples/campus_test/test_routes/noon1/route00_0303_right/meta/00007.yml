ublox_latitude: 34.6947216
ublox_longitude: 137.4204976
wit_EKF_rpy:
- 0.2619776460528587
- 0.08714226035235462
- 13.17661702959374
whill_local_position_xyz:
- 6.909153871559514
- 81.61886960954736
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5499539423358324
whill_steering: -0.25
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.459259259259259
- 8.014814814814816
sim_time: 77.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008656322651722257
- -0.0002829272876614479
- -0.13360386582162176
wit_linear_acceleration_xyz:
- -0.037190494099586
- -0.12178391982500816
- 9.841484206507264
wit_magnetic_field_xyz:
- 41.770414102952905
- -8.36439267741766
- -32.04870604829436
sim_true_position_xy:
- 44.23918935537988
- -31.32431243981716
sim_true_heading: 0.23989946660626638
sim_true_latitude: 34.69471763267643
sim_true_longitude: 137.4204828239724
sim_true_wheel_angular_velo:
- 8.495617693363998
- 8.054701914864063
sim_gnss_error_en:
- 1.3516132730595924
- 0.4359251817906962
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.25
- 0.98
sim_perturbation: ''
