ublox_latitude: 34.6945321
ublox_longitude: 137.4205695
wit_EKF_rpy:
- 0.27024762358542365
- -0.17782212765438812
- 15.981042987108474
whill_local_position_xyz:
- 7.8274270650368845
- 60.07400880311645
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6044199876275762
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.251851851851852
sim_time: 60.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008491511617477099
- -0.001255851063220603
- 0.008051937117978518
wit_linear_acceleration_xyz:
- -0.03617626827661351
- 0.054647750921555244
- 9.824121017686066
wit_magnetic_field_xyz:
- 40.987684657989824
- -9.652680926137378
- -32.30253791808131
sim_true_position_xy:
- 50.640034216982606
- -51.99341005781016
sim_true_heading: 0.28816960923120183
sim_true_latitude: 34.69453131517817
sim_true_longitude: 137.42055268118708
sim_true_wheel_angular_velo:
- 8.284848517439034
- 8.306491978272765
sim_gnss_error_en:
- 1.5429293491234937
- 0.09069036951316059
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
