ublox_latitude: 34.6947514
ublox_longitude: 137.4205004
wit_EKF_rpy:
- 0.3467690283679517
- 0.1075983256669746
- -23.388437281870143
whill_local_position_xyz:
- 7.97713200778502
- 84.76752614507446
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.9112628182977685
whill_steering: -0.16
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.503703703703705
- 7.844444444444445
sim_time: 80.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015329573647778862
- -0.0004854480215840155
- -0.20869912774670832
wit_linear_acceleration_xyz:
- -0.007377530263819612
- -0.19801586657724485
- 9.844953130446786
wit_magnetic_field_xyz:
- 37.7748965682429
- 9.683704569427977
- -31.554782628400254
sim_true_position_xy:
- 44.45792128641402
- -27.99523329199762
sim_true_heading: -0.39772334621830385
sim_true_latitude: 34.69474764194508
sim_true_longitude: 137.42048521137525
sim_true_wheel_angular_velo:
- 8.53868657016553
- 7.871759126729956
sim_gnss_error_en:
- 1.3898093962409643
- 0.4125886040033415
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.16
- 0.99
sim_perturbation: ''
