ublox_latitude: 34.6939739
ublox_longitude: 137.4206637
wit_EKF_rpy:
- 0.14481289134459305
- 0.39731428447047246
- 106.21863637281639
whill_local_position_xyz:
- 50.36621470640457
- 87.62238845337747
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.030132434007846418
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.414814814814815
- 8.148148148148149
sim_time: 111.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012415923336181961
- 0.0006366293539277439
- -0.055134366526482806
wit_linear_acceleration_xyz:
- 0.010127204240692855
- -0.04377197920182004
- 9.755546143771976
wit_magnetic_field_xyz:
- 5.35556152749686
- -35.1150435340132
- -31.962545384073717
sim_true_position_xy:
- 61.02040943162881
- -114.54252046591942
sim_true_heading: 1.8322667170886424
sim_true_latitude: 34.69396747887299
sim_true_longitude: 137.42066596723583
sim_true_wheel_angular_velo:
- 8.316994827476798
- 8.13977291512978
sim_gnss_error_en:
- -0.20610236206934496
- 0.7177527462997202
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
