ublox_latitude: 34.6948119
ublox_longitude: 137.4206521
wit_EKF_rpy:
- 0.17934600998479802
- 0.09692901577272184
- -73.49025814946125
whill_local_position_xyz:
- 23.82267377920224
- 88.88398015644302
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05845121014615578
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.377777777777778
- 8.200000000000001
sim_time: 96.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -5.37442638996415e-05
- -0.002768043054422251
- -0.021284607236059797
wit_linear_acceleration_xyz:
- -0.016591385679671798
- 0.003212911803420612
- 9.807288397580525
wit_magnetic_field_xyz:
- 15.38932017081734
- 22.996631232075334
- -31.08945086995016
sim_true_position_xy:
- 60.39054208657022
- -20.308211791702835
sim_true_heading: -1.282457276730802
sim_true_latitude: 34.69481693415364
sim_true_longitude: 137.4206590996959
sim_true_wheel_angular_velo:
- 8.332992285961582
- 8.264645805259262
sim_gnss_error_en:
- -0.6452140715229153
- -0.5624894824205824
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
