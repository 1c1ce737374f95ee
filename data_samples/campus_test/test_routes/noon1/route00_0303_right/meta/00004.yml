ublox_latitude: 34.6947116
ublox_longitude: 137.4205013
wit_EKF_rpy:
- 0.20171508260249552
- 0.4150610927999545
- 16.971559786428017
whill_local_position_xyz:
- 6.9261871851437
- 80.68964039909584
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6163833556434284
whill_steering: -0.12
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.355555555555556
- 8.192592592592593
sim_time: 76.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007535178394204456
- -0.001726775205154372
- -0.041933620780961633
wit_linear_acceleration_xyz:
- -0.03785631524224327
- -0.019176179894239365
- 9.826914280755632
wit_magnetic_field_xyz:
- 41.63866257437214
- -10.966257768315861
- -32.18604404160089
sim_true_position_xy:
- 44.49593206459145
- -32.221128473681354
sim_true_heading: 0.30593196077263674
sim_true_latitude: 34.69470954850728
sim_true_longitude: 137.42048562600036
sim_true_wheel_angular_velo:
- 8.364619485761791
- 8.224863738374548
sim_gnss_error_en:
- 1.436254107220701
- 0.2277976772644646
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.12
- 1.0
sim_perturbation: ''
