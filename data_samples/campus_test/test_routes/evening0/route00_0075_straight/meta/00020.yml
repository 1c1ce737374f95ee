ublox_latitude: 34.6941399
ublox_longitude: 137.4207028
wit_EKF_rpy:
- 0.03144613365254892
- -0.16289387037792655
- 20.244282912024232
whill_local_position_xyz:
- 9.961006160429035
- 15.758827829459324
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6385679500903692
whill_steering: 0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.303703703703704
sim_time: 23.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0021804213194865536
- -0.0008337386493713691
- 0.03186472479126969
wit_linear_acceleration_xyz:
- 0.005793800356235416
- 0.043823642524523754
- 9.854239954766447
wit_magnetic_field_xyz:
- 41.16882661983986
- -11.840296522170943
- -31.46333676937343
sim_true_position_xy:
- 63.71812348018176
- -94.62038279941409
sim_true_heading: 0.3021908042843622
sim_true_latitude: 34.69414706261454
sim_true_longitude: 137.42069541116848
sim_true_wheel_angular_velo:
- 8.205551429653314
- 8.299081850203548
sim_gnss_error_en:
- 0.6754335798376677
- -0.7942099346446894
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 1.0
sim_perturbation: ''
