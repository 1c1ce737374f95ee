ublox_latitude: 34.6941236
ublox_longitude: 137.4207058
wit_EKF_rpy:
- 0.1783503818355928
- 0.16124916594171715
- 17.586141277477527
whill_local_position_xyz:
- 9.986884666478053
- 13.326545753590398
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6290758737808584
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.37037037037037
- 8.237037037037037
sim_time: 22.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0021348872030701556
- 0.00019066251002305837
- -0.02996066818311442
wit_linear_acceleration_xyz:
- 0.016761868686109075
- -0.006953672251657911
- 9.836223809160408
wit_magnetic_field_xyz:
- 40.56187242794301
- -10.86238587714451
- -31.78621615550281
sim_true_position_xy:
- 64.34168696641724
- -96.95364107533665
sim_true_heading: 0.28882439968861906
sim_true_latitude: 34.69412602991144
sim_true_longitude: 137.4207022164802
sim_true_wheel_angular_velo:
- 8.35979901197504
- 8.257950257035885
sim_gnss_error_en:
- 0.3328626060453509
- -0.26509699628071665
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
