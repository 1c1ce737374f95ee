ublox_latitude: 34.6944995
ublox_longitude: 137.4205769
wit_EKF_rpy:
- 0.27260837486018513
- -0.09559507040204611
- 16.436302266744473
whill_local_position_xyz:
- 7.988226262106531
- 56.35626799494102
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6131670486861225
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.251851851851852
sim_time: 57.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015278090953621756
- -0.0017922422053719563
- 0.025640367013659078
wit_linear_acceleration_xyz:
- -0.005858648585421681
- 0.07664106041666559
- 9.807537366647132
wit_magnetic_field_xyz:
- 41.436737592300986
- -9.501500044042174
- -32.338673196226054
sim_true_position_xy:
- 51.733029383185546
- -55.563173197177846
sim_true_heading: 0.2954507931753563
sim_true_latitude: 34.694499136249384
sim_true_longitude: 137.42056460982826
sim_true_wheel_angular_velo:
- 8.212285550920745
- 8.288429364052304
sim_gnss_error_en:
- 1.1234964869717208
- 0.04131186495788208
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
