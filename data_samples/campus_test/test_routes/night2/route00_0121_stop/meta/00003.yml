ublox_latitude: 34.6942046
ublox_longitude: 137.4206633
wit_EKF_rpy:
- 0.09956300864503324
- 0.10257658533858217
- 15.87432797377113
whill_local_position_xyz:
- 9.382912970595521
- 23.93605004307229
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6323995537346512
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 2.392592592592593
- 2.3777777777777778
sim_time: 31.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003662778541866852
- -0.0035079639605535167
- -0.0003507885326198823
wit_linear_acceleration_xyz:
- -0.6620015210740682
- 0.01625815471363905
- 9.806758478269078
wit_magnetic_field_xyz:
- 41.710005783470535
- -9.991733586296874
- -32.120260956715754
sim_true_position_xy:
- 61.256859457326414
- -86.77347880987493
sim_true_heading: 0.2948219389212339
sim_true_latitude: 34.69421779702356
sim_true_longitude: 137.42066854982738
sim_true_wheel_angular_velo:
- 2.3844640745491557
- 2.383961777035982
sim_gnss_error_en:
- -0.4841436249952331
- -1.4608629118864918
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
