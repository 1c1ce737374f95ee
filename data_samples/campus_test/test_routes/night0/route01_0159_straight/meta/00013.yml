ublox_latitude: 34.6946501
ublox_longitude: 137.4205464
wit_EKF_rpy:
- 0.03572208162762027
- 0.44871998983865824
- -162.82626222181915
whill_local_position_xyz:
- 39.25101689986869
- 12.114239367727423
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5469461046651982
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.355555555555556
- 8.303703703703704
sim_time: 43.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00034252330055026606
- -0.0004302800262324157
- -0.04991264281594717
wit_linear_acceleration_xyz:
- -0.010338553320405558
- -0.05877892227754633
- 9.832374628961121
wit_magnetic_field_xyz:
- -23.430417167293257
- -3.1242437495525808
- -30.764360377281445
sim_true_position_xy:
- 49.96261640683356
- -39.54978690623788
sim_true_heading: -2.851326152914141
sim_true_latitude: 34.69464348561672
sim_true_longitude: 137.42054528864026
sim_true_wheel_angular_velo:
- 8.36296153182456
- 8.20124662120113
sim_gnss_error_en:
- 0.10344724210558556
- 0.733258909821479
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
