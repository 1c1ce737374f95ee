ublox_latitude: 34.6947465
ublox_longitude: 137.4205306
wit_EKF_rpy:
- 0.07728907942174601
- 0.388523551123822
- 134.28267503277402
whill_local_position_xyz:
- 37.41476789117021
- 0.45151933202013855
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.4616347484778471
whill_steering: 0.42
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.037037037037037
- 7.155555555555556
sim_time: 32.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019464473638946818
- -0.0022055933698406156
- 0.35795428506540145
wit_linear_acceleration_xyz:
- -0.02223691050084097
- 0.3696909189505071
- 9.833376031190708
wit_magnetic_field_xyz:
- -10.824744717021554
- -31.294650540093564
- -32.06355107837716
sim_true_position_xy:
- 47.89934615943293
- -27.927675889562874
sim_true_heading: 2.3420835478377775
sim_true_latitude: 34.69474825077164
sim_true_longitude: 137.42052277090608
sim_true_wheel_angular_velo:
- 6.017341382349536
- 7.174429706007011
sim_gnss_error_en:
- 0.7153826721141174
- -0.19564287717066073
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.42
- 0.8
sim_perturbation: ''
