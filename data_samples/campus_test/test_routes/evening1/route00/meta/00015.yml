ublox_latitude: 34.6957731
ublox_longitude: 137.4186048
wit_EKF_rpy:
- -0.08778636581616046
- -0.33365690481857674
- 114.92934008205624
whill_local_position_xyz:
- 2.936655383900541
- 0.011610009965205679
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.017078820468501475
whill_steering: 0.1
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.066666666666667
- 7.177777777777778
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017610628411310761
- 0.0029184844733104232
- 0.03968543531462485
wit_linear_acceleration_xyz:
- 0.04611814086051412
- 0.02607376079198939
- 9.82732154088294
wit_magnetic_field_xyz:
- -1.66605932771577
- -36.69072645530982
- -32.6126152710589
sim_true_position_xy:
- -128.53453526001263
- 86.61860400548358
sim_true_heading: 1.9953934104066793
sim_true_latitude: 34.69578079688249
sim_true_longitude: 137.41859716352297
sim_true_wheel_angular_velo:
- 7.091166147904807
- 7.211692805460745
sim_gnss_error_en:
- 0.6983192311948474
- -0.8529536271089947
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
