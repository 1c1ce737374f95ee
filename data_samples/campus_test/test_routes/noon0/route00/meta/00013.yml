ublox_latitude: 34.6957744
ublox_longitude: 137.4186132
wit_EKF_rpy:
- -0.04125644118371458
- -0.16412231439177682
- 114.81882209043508
whill_local_position_xyz:
- 2.4346889611183133
- 0.017634676099420245
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.015106170528094915
whill_steering: 0.03
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.140740740740741
- 7.170370370370371
sim_time: 3.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0034203118208370603
- -0.0017153266623261883
- 0.008157046025616706
wit_linear_acceleration_xyz:
- 0.03914753431907792
- 0.0007082886658425804
- 9.787602121235793
wit_magnetic_field_xyz:
- -1.281105435601145
- -35.58509968673402
- -31.30678546348463
sim_true_position_xy:
- -128.0666911207337
- 86.81543429236653
sim_true_heading: 1.9926561235601783
sim_true_latitude: 34.695782571225735
sim_true_longitude: 137.41860226958255
sim_true_wheel_angular_velo:
- 7.157781641390116
- 7.172907162127396
sim_gnss_error_en:
- 1.0021264724419165
- -0.9071836332632639
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
