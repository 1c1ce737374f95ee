ublox_latitude: 34.6957665
ublox_longitude: 137.418591
wit_EKF_rpy:
- 0.4322014461918398
- -0.08478925945410584
- 123.36795795561953
whill_local_position_xyz:
- 4.303872373109757
- 0.1205386013121297
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.16149629639620228
whill_steering: 0.33
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.777777777777778
- 7.488888888888889
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0018430044869746942
- -0.002125518875921637
- 0.2121238307729005
wit_linear_acceleration_xyz:
- 0.0034330534955165307
- 0.29963915599777985
- 9.827835942193158
wit_magnetic_field_xyz:
- -5.350828212485441
- -34.32616607727752
- -32.44632119276696
sim_true_position_xy:
- -129.75014686495322
- 85.97229199309
sim_true_heading: 2.141264589964768
sim_true_latitude: 34.69577497068745
sim_true_longitude: 137.41858389633728
sim_true_wheel_angular_velo:
- 6.819297531390337
- 7.508511231303133
sim_gnss_error_en:
- 0.6518536522592469
- -0.9432447685071804
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
