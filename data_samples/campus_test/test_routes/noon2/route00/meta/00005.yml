ublox_latitude: 34.6958043
ublox_longitude: 137.4186244
wit_EKF_rpy:
- 0.07214679311980267
- 0.13721047800061653
- 114.54632481756659
whill_local_position_xyz:
- 0.45188860781433254
- 0.0004923997172308134
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0008077548791195023
whill_steering: 0.0
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 5.0888888888888895
- 5.0962962962962965
sim_time: 1.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009986727446385706
- -0.002149201266067155
- -0.0030495852042724814
wit_linear_acceleration_xyz:
- 0.5098907636680028
- 0.01065718020725612
- 9.78902405882032
wit_magnetic_field_xyz:
- -0.6396964308184737
- -36.01961807792983
- -32.93061506249991
sim_true_position_xy:
- -126.25679286271202
- 87.61423349238113
sim_true_heading: 1.9784945523799387
sim_true_latitude: 34.69578977205547
sim_true_longitude: 137.41862202284187
sim_true_wheel_angular_velo:
- 5.085834321152281
- 5.08315488818417
sim_gnss_error_en:
- 0.21347574797639798
- 1.6149370066323945
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
