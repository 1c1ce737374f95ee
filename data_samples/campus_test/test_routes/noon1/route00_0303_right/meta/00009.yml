ublox_latitude: 34.6947242
ublox_longitude: 137.4204971
wit_EKF_rpy:
- 0.08016798067274188
- 0.2837624728279228
- 8.150031101971456
whill_local_position_xyz:
- 6.947350797568224
- 82.23384767190402
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4621721423993996
whill_steering: -0.28
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.555555555555555
- 7.903703703703704
sim_time: 78.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005441666858887853
- -0.0013691630693820952
- -0.20075037316470234
wit_linear_acceleration_xyz:
- -0.004156052033252878
- -0.23580175546083335
- 9.813058822837666
wit_magnetic_field_xyz:
- 41.91629144575046
- -5.713277670534853
- -32.36231498562197
sim_true_position_xy:
- 44.11694312320285
- -30.718124699176432
sim_true_heading: 0.15251155947499662
sim_true_latitude: 34.69472309703258
sim_true_longitude: 137.42048148981564
sim_true_wheel_angular_velo:
- 8.569637674219818
- 7.914790733753318
sim_gnss_error_en:
- 1.426722482638944
- 0.12337910127263324
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.28
- 0.98
sim_perturbation: ''
