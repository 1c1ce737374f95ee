ublox_latitude: 34.6958098
ublox_longitude: 137.418631
wit_EKF_rpy:
- 0.1851883748138619
- 0.050519723499809474
- 113.2012737768492
whill_local_position_xyz:
- 0.05699998395118996
- 3.835133170100142e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.001127526263409573
whill_steering: -0.01
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.4814814814814816
- 1.525925925925926
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008159480079753497
- -0.00024587310323461896
- -0.00011166112889568892
wit_linear_acceleration_xyz:
- 0.48024301167219346
- 0.03197046635619391
- 9.805468527788827
wit_magnetic_field_xyz:
- -0.245901562118152
- -36.3816741960131
- -31.717719210910936
sim_true_position_xy:
- -125.90666639418177
- 87.76559886137224
sim_true_heading: 1.9791443041682584
sim_true_latitude: 34.6957911365494
sim_true_longitude: 137.41862584412877
sim_true_wheel_angular_velo:
- 1.5066743234070357
- 1.5138628809012231
sim_gnss_error_en:
- 0.46905203217368735
- 2.0717664414212544
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
