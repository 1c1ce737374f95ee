ublox_latitude: 34.6947666
ublox_longitude: 137.4205589
wit_EKF_rpy:
- 0.07469444756050361
- 0.3796072728070217
- 108.42963427334821
whill_local_position_xyz:
- 34.36610670886066
- -0.05791150500781259
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.018831625948135044
whill_steering: 0.04
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.703703703703704
- 6.851851851851852
sim_time: 29.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 2.5674979291857077e-06
- -0.0001485919426835713
- 0.024287057314596298
wit_linear_acceleration_xyz:
- -0.053906958557256884
- 0.03610386515468414
- 9.813308588475119
wit_magnetic_field_xyz:
- 2.6946680640605316
- -36.123365234781794
- -31.287743313870184
sim_true_position_xy:
- 50.850583881832186
- -26.544153292076054
sim_true_heading: 1.8652803720741105
sim_true_latitude: 34.694760722100284
sim_true_longitude: 137.42055498064025
sim_true_wheel_angular_velo:
- 6.698378292086199
- 6.771750219816555
sim_gnss_error_en:
- 0.3584200267965867
- 0.6509022174397975
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.8
sim_perturbation: ''
