ublox_latitude: 34.694209
ublox_longitude: 137.4206594
wit_EKF_rpy:
- 0.11976424771726406
- -0.18516065800861817
- 15.916152425326166
whill_local_position_xyz:
- 9.363830286867932
- 24.24457153347717
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6336950527550163
whill_steering: 0.01
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 3.155555555555556
- 3.125925925925926
sim_time: 32.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00032736744139783106
- -0.003178685640450345
- 0.00668374794753765
wit_linear_acceleration_xyz:
- 0.465021051844363
- 0.02277946160885346
- 9.805334814927363
wit_magnetic_field_xyz:
- 41.314148907270216
- -9.883816639319917
- -32.46725303293415
sim_true_position_xy:
- 61.167819950283935
- -86.48061306957926
sim_true_heading: 0.29635313584085754
sim_true_latitude: 34.69422043700523
sim_true_longitude: 137.42066757808237
sim_true_wheel_angular_velo:
- 3.1407479349149066
- 3.1587459204970747
sim_gnss_error_en:
- -0.7483993482592824
- -1.268885471187803
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.8
sim_perturbation: ''
