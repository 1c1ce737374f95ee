ublox_latitude: 34.6948319
ublox_longitude: 137.4206772
wit_EKF_rpy:
- 0.00450371736480499
- 0.28271100323169285
- -73.07048621945961
whill_local_position_xyz:
- 26.170399939814164
- 88.48505594110276
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05633149518151977
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.222222222222223
- 8.340740740740742
sim_time: 97.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0020006535760109566
- -0.00047611870626728997
- -0.007664789130006153
wit_linear_acceleration_xyz:
- 0.01835197174715083
- -0.004908226669933834
- 9.791644475721446
wit_magnetic_field_xyz:
- 15.276312753096855
- 22.919204929753775
- -30.082708343394238
sim_true_position_xy:
- 62.471319550605585
- -19.64722683079439
sim_true_heading: -1.275406873187983
sim_true_latitude: 34.69482289233742
sim_true_longitude: 137.42068180925764
sim_true_wheel_angular_velo:
- 8.313599963891111
- 8.300984664293807
sim_gnss_error_en:
- -0.4261961198840752
- 1.0032363024148472
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
