ublox_latitude: 34.6947544
ublox_longitude: 137.4205533
wit_EKF_rpy:
- 0.05328435395134803
- 0.030499413717517923
- 107.13493340582386
whill_local_position_xyz:
- 34.71985886375428
- 0.09306169231511942
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.01228075626606569
whill_steering: 0.05
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.777777777777778
- 6.7555555555555555
sim_time: 29.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0024876192909578203
- -0.002560419227027485
- 0.0032496165157967615
wit_linear_acceleration_xyz:
- -0.0052396502093298904
- 0.014759343480848336
- 9.84312969822863
wit_magnetic_field_xyz:
- 2.956750266531627
- -36.131652731111835
- -32.01362441752867
sim_true_position_xy:
- 50.35753594318525
- -26.765014777158534
sim_true_heading: 1.8680293986373098
sim_true_latitude: 34.69475873121566
sim_true_longitude: 137.42054959952742
sim_true_wheel_angular_velo:
- 6.755479672994659
- 6.774190125721312
sim_gnss_error_en:
- 0.33993398201949315
- -0.47904301128261617
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.81
sim_perturbation: ''
