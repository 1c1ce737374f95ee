ublox_latitude: 34.6943088
ublox_longitude: 137.4206679
wit_EKF_rpy:
- -0.018020126848606544
- 0.0746492678243763
- -162.88197116956
whill_local_position_xyz:
- 39.755961662002996
- 50.49361142623301
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5616264169860468
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.451851851851853
- 8.170370370370371
sim_time: 74.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 9.593409639225703e-05
- 0.0034000345134472766
- -0.024295742374190053
wit_linear_acceleration_xyz:
- 0.02050283139205327
- -0.0335708092692851
- 9.847828108393506
wit_magnetic_field_xyz:
- -22.793390224751082
- -2.375405699304983
- -31.026684543503546
sim_true_position_xy:
- 61.09008255301684
- -76.01076192597073
sim_true_heading: -2.838931704325481
sim_true_latitude: 34.694314815270374
sim_true_longitude: 137.4206667304228
sim_true_wheel_angular_velo:
- 8.296920260477716
- 8.215768290714799
sim_gnss_error_en:
- 0.11094894633702385
- -0.6622568544159033
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
