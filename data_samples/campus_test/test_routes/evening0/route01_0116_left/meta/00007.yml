ublox_latitude: 34.6947548
ublox_longitude: 137.4205411
wit_EKF_rpy:
- 0.05167071387195497
- 0.3838790317181383
- 111.57056156220959
whill_local_position_xyz:
- 35.977432967710946
- 0.10796476845961965
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06516198946334623
whill_steering: 0.26
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.42962962962963
- 6.859259259259259
sim_time: 30.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019828378981793927
- -0.001638926566457198
- 0.13749974799545742
wit_linear_acceleration_xyz:
- -0.021374529730984648
- 0.14816319682295676
- 9.823645364063433
wit_magnetic_field_xyz:
- 0.8232190455442505
- -35.374384576832064
- -32.07973408809533
sim_true_position_xy:
- 49.16388474795334
- -27.162381328902615
sim_true_heading: 1.9456244755983807
sim_true_latitude: 34.694755149297194
sim_true_longitude: 137.42053657205724
sim_true_wheel_angular_velo:
- 6.408034956130737
- 6.866238331731678
sim_gnss_error_en:
- 0.41107533718734396
- -0.037061225015898425
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.26
- 0.79
sim_perturbation: ''
