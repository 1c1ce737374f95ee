ublox_latitude: 34.6947014
ublox_longitude: 137.4204843
wit_EKF_rpy:
- -0.19951880282435133
- -0.009306283729427581
- 17.624576939129327
whill_local_position_xyz:
- 5.698553180482876
- 81.19146476476794
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.616814486487053
whill_steering: -0.16
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.318518518518518
- 8.103703703703705
sim_time: 79.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004657823605822862
- 0.002819551773530002
- -0.058045293743726245
wit_linear_acceleration_xyz:
- -0.009518457229783646
- -0.1083068251167624
- 9.80539538738845
wit_magnetic_field_xyz:
- 41.15265938675186
- -10.537307279616726
- -32.59920703458674
sim_true_position_xy:
- 44.39506905346183
- -31.698571731787688
sim_true_heading: 0.27770940861658566
sim_true_latitude: 34.69471425898863
sim_true_longitude: 137.42048452521476
sim_true_wheel_angular_velo:
- 8.336145747386066
- 8.133576944831008
sim_gnss_error_en:
- -0.022145748839688506
- -1.4290029037530865
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.16
- 1.0
sim_perturbation: ''
