ublox_latitude: 34.6957948
ublox_longitude: 137.4186205
wit_EKF_rpy:
- -0.04913964329019879
- -0.1536150354470182
- 113.33219913196456
whill_local_position_xyz:
- 0.45166509157080187
- -0.0009269482256390868
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.00530517114809517
whill_steering: -0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 5.0814814814814815
- 5.0888888888888895
sim_time: 1.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016736496443450887
- 0.001310054300307614
- -0.012189477798198773
wit_linear_acceleration_xyz:
- 0.5152915939475603
- -0.017010331485903224
- 9.847729957707877
wit_magnetic_field_xyz:
- 0.05829264426538196
- -35.129129920117286
- -32.811551509602765
sim_true_position_xy:
- -126.25723631482747
- 87.61526419791753
sim_true_heading: 1.9731655406662174
sim_true_latitude: 34.69578978134649
sim_true_longitude: 137.41862201800183
sim_true_wheel_angular_velo:
- 5.104956956582348
- 5.064032252754102
sim_gnss_error_en:
- -0.1434316858093583
- 0.5568584357587841
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
