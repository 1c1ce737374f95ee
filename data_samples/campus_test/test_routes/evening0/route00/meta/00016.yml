ublox_latitude: 34.6957647
ublox_longitude: 137.4185984
wit_EKF_rpy:
- -0.02570817056911813
- -0.03042934895574269
- 114.72056405476094
whill_local_position_xyz:
- 3.2270578340703335
- 0.05883292372209446
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.03884310474933579
whill_steering: 0.13
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.0888888888888895
- 7.251851851851852
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0021551364459878194
- -0.00037971503855954724
- 0.05331018187312865
wit_linear_acceleration_xyz:
- 0.03854814031434686
- 0.05073258236533775
- 9.819019567378959
wit_magnetic_field_xyz:
- -1.3794691616149284
- -36.91830602016751
- -32.150451278129886
sim_true_position_xy:
- -128.77546249672568
- 86.46571054777887
sim_true_heading: 2.016287928590142
sim_true_latitude: 34.69577941862678
sim_true_longitude: 137.41859453404663
sim_true_wheel_angular_velo:
- 7.089699628887566
- 7.258788856131673
sim_gnss_error_en:
- 0.3545757631915519
- -1.6325230513267421
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
