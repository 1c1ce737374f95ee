ublox_latitude: 34.6941218
ublox_longitude: 137.4207129
wit_EKF_rpy:
- 0.012947778491034161
- 0.33692632023299046
- 18.048936971738243
whill_local_position_xyz:
- 10.034624502963874
- 14.212599918797006
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6008738182715732
whill_steering: 0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.281481481481482
sim_time: 22.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0031118728567848366
- 0.00028357174066286983
- 0.013940065633440751
wit_linear_acceleration_xyz:
- -0.024444009029484803
- 0.018625220035194436
- 9.825173717949115
wit_magnetic_field_xyz:
- 41.61371588931902
- -11.335227262850562
- -31.736659485235734
sim_true_position_xy:
- 64.14862263021129
- -96.10756270305411
sim_true_heading: 0.2642742554514519
sim_true_latitude: 34.694133656718414
sim_true_longitude: 137.42070010946634
sim_true_wheel_angular_velo:
- 8.247396046504686
- 8.289814727497104
sim_gnss_error_en:
- 1.1695294690908746
- -1.3187577855506223
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.99
sim_perturbation: ''
