ublox_latitude: 34.6942706
ublox_longitude: 137.42067
wit_EKF_rpy:
- 0.035152223272139065
- -0.07764531929347367
- -163.80361864403952
whill_local_position_xyz:
- 39.50756646045517
- 53.89407071453274
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5653003142988648
whill_steering: -0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.155555555555555
sim_time: 77.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002688421549046545
- -0.0007093937149660993
- 0.002417874965455597
wit_linear_acceleration_xyz:
- -0.020052736602242667
- 0.010366265126657353
- 9.799966566134247
wit_magnetic_field_xyz:
- -22.86297425451532
- -3.3378992435444
- -30.033423188412833
sim_true_position_xy:
- 62.193927905028204
- -79.65095245759784
sim_true_heading: -2.8412242397978456
sim_true_latitude: 34.694282001475784
sim_true_longitude: 137.42067877740135
sim_true_wheel_angular_velo:
- 8.152930461905498
- 8.16400534799526
sim_gnss_error_en:
- -0.8047325953138997
- -1.2661678344373148
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.96
sim_perturbation: ''
