ublox_latitude: 34.6945097
ublox_longitude: 137.4205742
wit_EKF_rpy:
- 0.3739455166898639
- 0.48487825368693965
- 16.85884780070967
whill_local_position_xyz:
- 7.911770152573542
- 57.90379196658249
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6201700132358097
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.303703703703704
- 8.266666666666667
sim_time: 58.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0018613644129259282
- -0.002662323860138482
- -0.007829553539548999
wit_linear_acceleration_xyz:
- -0.016522800335705412
- 0.05275509559973449
- 9.82966347408254
wit_magnetic_field_xyz:
- 41.61106862963569
- -10.692708548913037
- -31.919938932838487
sim_true_position_xy:
- 51.269482883477494
- -54.07937911510068
sim_true_heading: 0.30312345135923024
sim_true_latitude: 34.694512511620374
sim_true_longitude: 137.42055955081173
sim_true_wheel_angular_velo:
- 8.32000328279309
- 8.28855958561066
sim_gnss_error_en:
- 1.3412314115432105
- -0.3172370703921115
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
