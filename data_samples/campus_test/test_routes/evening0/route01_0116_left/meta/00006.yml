ublox_latitude: 34.6947499
ublox_longitude: 137.4205503
wit_EKF_rpy:
- 0.10666782100558764
- 0.3958267695289784
- 109.79662503359933
whill_local_position_xyz:
- 35.7285726248186
- 0.09581089570710345
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.033993637383284946
whill_steering: 0.22
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.548148148148148
- 6.814814814814815
sim_time: 30.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0028570506505910566
- -0.004122533940324533
- 0.09707614233966713
wit_linear_acceleration_xyz:
- -0.04547646199206086
- 0.11781469162487754
- 9.799186795578782
wit_magnetic_field_xyz:
- 1.3705712225554376
- -36.161237669313714
- -32.45151849729774
sim_true_position_xy:
- 49.39740722569876
- -27.07490815879763
sim_true_heading: 1.9144466295449272
sim_true_latitude: 34.694755937794284
sim_true_longitude: 137.42053912071447
sim_true_wheel_angular_velo:
- 6.4993714588713125
- 6.830523346757344
sim_gnss_error_en:
- 1.026531482007436
- -0.6697921887857106
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.22
- 0.79
sim_perturbation: ''
