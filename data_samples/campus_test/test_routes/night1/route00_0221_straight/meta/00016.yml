ublox_latitude: 34.6945144
ublox_longitude: 137.4205526
wit_EKF_rpy:
- 0.02302660132984358
- -0.08287572528744713
- 16.005584537734514
whill_local_position_xyz:
- 7.36819990349796
- 59.66133297835099
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.624562197362418
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.244444444444445
sim_time: 59.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016651338470054383
- 0.0013094386610440537
- -0.025412002040509148
wit_linear_acceleration_xyz:
- -0.01910848097871657
- -0.02661015937746311
- 9.834283405231465
wit_magnetic_field_xyz:
- 41.678594613210336
- -9.85437112209693
- -32.82189982534617
sim_true_position_xy:
- 50.768524033876744
- -52.65703229357075
sim_true_heading: 0.2951742186701889
sim_true_latitude: 34.694525333089665
sim_true_longitude: 137.42055408347454
sim_true_wheel_angular_velo:
- 8.284345493524487
- 8.201964370683626
sim_gnss_error_en:
- -0.1320482682897943
- -1.213873625654597
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
