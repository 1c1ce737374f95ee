ublox_latitude: 34.6943062
ublox_longitude: 137.4206594
wit_EKF_rpy:
- -0.13884443383298178
- 0.01834340245053512
- -163.79325009728603
whill_local_position_xyz:
- 39.471573373878606
- 49.56991108430608
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5652258306129703
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.244444444444445
- 8.22962962962963
sim_time: 73.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0033020824484450637
- -0.0009876755097832906
- 0.00684341933572177
wit_linear_acceleration_xyz:
- 0.007973012751672646
- -0.013930827532491884
- 9.801848817924729
wit_magnetic_field_xyz:
- -22.42212956459447
- -3.377592502071631
- -30.263161967025486
sim_true_position_xy:
- 60.92347046312533
- -75.51086076909102
sim_true_heading: -2.8409933528820472
sim_true_latitude: 34.694319321533605
sim_true_longitude: 137.42066491207288
sim_true_wheel_angular_velo:
- 8.24451458941538
- 8.267691411954209
sim_gnss_error_en:
- -0.5087305082098817
- -1.4585809690863574
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
