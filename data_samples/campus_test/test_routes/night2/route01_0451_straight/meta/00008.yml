ublox_latitude: 34.693968
ublox_longitude: 137.4206535
wit_EKF_rpy:
- -0.016699873926039086
- 0.16441206138027042
- 106.93986114952942
whill_local_position_xyz:
- 53.45923932694522
- 86.39536047811643
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.058468819670190054
whill_steering: -0.08
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.207407407407407
sim_time: 114.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0022208159836803985
- -0.0007013273537761017
- -0.05545013368177125
wit_linear_acceleration_xyz:
- -0.028115751088337294
- -0.07105779753995511
- 9.798000047646914
wit_magnetic_field_xyz:
- 3.577404849238838
- -35.739057208945724
- -31.30068061951909
sim_true_position_xy:
- 60.38540616748653
- -114.74625871944943
sim_true_heading: 1.8500077619810495
sim_true_latitude: 34.693965642355145
sim_true_longitude: 137.42065903689462
sim_true_wheel_angular_velo:
- 8.353594500467487
- 8.175087015360821
sim_gnss_error_en:
- -0.5048357102522449
- 0.2668299033614846
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.08
- 0.99
sim_perturbation: ''
