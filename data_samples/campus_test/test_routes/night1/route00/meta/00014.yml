ublox_latitude: 34.6957862
ublox_longitude: 137.4185985
wit_EKF_rpy:
- -0.1525486561668443
- -0.09403744345790727
- 113.24864183964071
whill_local_position_xyz:
- 2.6981374230927155
- -0.027901132496183628
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.010719856235622533
whill_steering: 0.07
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.074074074074074
- 7.162962962962963
sim_time: 3.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003738653089694164
- 0.0032417266631307663
- 0.01352591842218048
wit_linear_acceleration_xyz:
- 0.004982865011113315
- -0.010053670821574445
- 9.805804764151842
wit_magnetic_field_xyz:
- 0.23976069286087784
- -35.19688866105015
- -32.71516620928301
sim_true_position_xy:
- -128.3205704505394
- 86.75275601230044
sim_true_heading: 1.9684649005880743
sim_true_latitude: 34.695782006193966
sim_true_longitude: 137.41859949873214
sim_true_wheel_angular_velo:
- 7.085693533227587
- 7.13650557648278
sim_gnss_error_en:
- -0.09046153787710645
- 0.4652402513164739
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
