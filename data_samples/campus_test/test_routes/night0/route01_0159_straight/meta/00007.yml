ublox_latitude: 34.6946626
ublox_longitude: 137.4205399
wit_EKF_rpy:
- 0.08290529357587831
- -0.218689038408985
- -158.94343563080733
whill_local_position_xyz:
- 39.27954477668476
- 10.25787102196403
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6119286466798286
whill_steering: -0.06
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 8.274074074074074
sim_time: 41.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010492714577603082
- -0.00023350892886490958
- 0.007253787371925316
wit_linear_acceleration_xyz:
- -0.0069115435473286885
- 0.02076203413154043
- 9.833433517080337
wit_magnetic_field_xyz:
- -22.636709513679385
- -1.0067405708756103
- -30.079140399950663
sim_true_position_xy:
- 49.36560721091328
- -37.8027266099676
sim_true_heading: -2.7866116470116578
sim_true_latitude: 34.694659234150535
sim_true_longitude: 137.42053877302408
sim_true_wheel_angular_velo:
- 8.168951521004958
- 8.182092578901628
sim_gnss_error_en:
- 0.10222720940522445
- 0.37385256581611676
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.98
sim_perturbation: ''
