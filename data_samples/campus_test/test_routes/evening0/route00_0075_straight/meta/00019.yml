ublox_latitude: 34.6941331
ublox_longitude: 137.4207069
wit_EKF_rpy:
- 0.01175555972556158
- -0.16390172037525685
- 19.810545511617544
whill_local_position_xyz:
- 9.980817949421608
- 15.449796299531405
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6308780985754507
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.281481481481482
sim_time: 23.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0028248800193341897
- -0.0003918469305059113
- 0.03705421289839156
wit_linear_acceleration_xyz:
- 0.005865390452675556
- 0.04682374581081431
- 9.818672040653228
wit_magnetic_field_xyz:
- 41.814924242001055
- -11.339384079998997
- -31.781262299168382
sim_true_position_xy:
- 63.80909629333365
- -94.91619192834472
sim_true_heading: 0.29432877057590945
sim_true_latitude: 34.69414439609995
sim_true_longitude: 137.42069640401138
sim_true_wheel_angular_velo:
- 8.199116803521497
- 8.307911403850145
sim_gnss_error_en:
- 0.9615882167074037
- -1.2503738659870702
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
