ublox_latitude: 34.6957635
ublox_longitude: 137.4185938
wit_EKF_rpy:
- -0.05379134393351064
- -0.006099767650296774
- 115.71198637870884
whill_local_position_xyz:
- 3.4964830499025146
- 0.07142191435126084
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0556150173312289
whill_steering: 0.18
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.0814814814814815
- 7.311111111111112
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020517193144363693
- -0.000963125223421209
- 0.08043000591919748
wit_linear_acceleration_xyz:
- 0.023266924509766296
- 0.07563179931007567
- 9.812997600909739
wit_magnetic_field_xyz:
- -1.84116312798538
- -37.00453973245398
- -31.90383142989127
sim_true_position_xy:
- -129.0177869816363
- 86.34766287138126
sim_true_heading: 2.03301221121745
sim_true_latitude: 34.69577835448069
sim_true_longitude: 137.4185918893154
sim_true_wheel_angular_velo:
- 7.073445533408168
- 7.326671919973292
sim_gnss_error_en:
- 0.1705385150054256
- -1.6519397132273812
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
