ublox_latitude: 34.6947558
ublox_longitude: 137.4205301
wit_EKF_rpy:
- 0.1433135831092545
- 0.1861468533968712
- 130.16198441792088
whill_local_position_xyz:
- 37.37692382946589
- 0.2247110314747365
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.36068984606969395
whill_steering: 0.38
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.237037037037037
- 7.325925925925926
sim_time: 32.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00063529293237203
- -0.0013594921166732415
- 0.3059483786682389
wit_linear_acceleration_xyz:
- -0.031962875281430984
- 0.33441844907801466
- 9.838069508555254
wit_magnetic_field_xyz:
- -9.259221706785274
- -32.633200254234346
- -31.566784554457737
sim_true_position_xy:
- 48.08926242874835
- -27.73440474060526
sim_true_heading: 2.2448222556907442
sim_true_latitude: 34.69474999296452
sim_true_longitude: 137.42052484365308
sim_true_wheel_angular_velo:
- 6.248455949950469
- 7.230937831725456
sim_gnss_error_en:
- 0.4846790002102551
- 0.6394896583835169
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.38
- 0.81
sim_perturbation: ''
