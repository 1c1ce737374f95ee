ublox_latitude: 34.6944963
ublox_longitude: 137.4205629
wit_EKF_rpy:
- -0.08259903605391183
- 0.18182018721880108
- 21.09379500203551
whill_local_position_xyz:
- 7.250733425073799
- 56.86663889964834
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.668934640609302
whill_steering: -0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.200000000000001
sim_time: 59.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0033777130135531647
- 0.004855000064853075
- 0.004166958467143291
wit_linear_acceleration_xyz:
- -0.00895615705587607
- -0.01122571033974979
- 9.824990938930785
wit_magnetic_field_xyz:
- 40.532956546187435
- -12.463766069601888
- -32.38955620451719
sim_true_position_xy:
- 51.53402474093206
- -55.08033595768147
sim_true_heading: 0.33175658180011647
sim_true_latitude: 34.69450348869352
sim_true_longitude: 137.4205624379382
sim_true_wheel_angular_velo:
- 8.22821108132278
- 8.23072402178892
sim_gnss_error_en:
- 0.044208653565008804
- -0.8008539093649367
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.98
sim_perturbation: ''
