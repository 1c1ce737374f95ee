ublox_latitude: 34.6939664
ublox_longitude: 137.4206437
wit_EKF_rpy:
- 0.03103754734448664
- 0.18801289286016723
- 102.1565146880977
whill_local_position_xyz:
- 54.99466480563703
- 86.24130764612676
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.14143796831473493
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.177777777777779
sim_time: 116.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002270682531450458
- 0.0001699448638110407
- -0.05661533792345289
wit_linear_acceleration_xyz:
- -0.009915493315165893
- -0.0640881633040502
- 9.79373571746493
wit_magnetic_field_xyz:
- 6.38154830126115
- -35.52921257623393
- -31.407823443182842
sim_true_position_xy:
- 58.88578941543953
- -115.1101247209648
sim_true_heading: 1.7677038585897336
sim_true_latitude: 34.6939623624492
sim_true_longitude: 137.42064267028616
sim_true_wheel_angular_velo:
- 8.321085414929145
- 8.141532081242847
sim_gnss_error_en:
- 0.0962489405048331
- 0.44645566116017277
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
