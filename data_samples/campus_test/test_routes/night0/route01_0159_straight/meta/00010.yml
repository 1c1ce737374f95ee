ublox_latitude: 34.6946599
ublox_longitude: 137.4205444
wit_EKF_rpy:
- 0.06289459273470953
- 0.2123094659939098
- -160.33287359367387
whill_local_position_xyz:
- 39.248112285657804
- 11.182009502736712
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5895531916639134
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.207407407407407
sim_time: 42.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012396224395138371
- 0.0008037917717145261
- -0.05519342917508973
wit_linear_acceleration_xyz:
- -0.03637396000356975
- -0.05985787521118731
- 9.81615957803649
wit_magnetic_field_xyz:
- -23.3087915409577
- -2.147287525540586
- -30.6237512787082
sim_true_position_xy:
- 49.67916283040906
- -38.66750249715383
sim_true_heading: -2.808990572119231
sim_true_latitude: 34.694651438796384
sim_true_longitude: 137.42054219509885
sim_true_wheel_angular_velo:
- 8.291352728037761
- 8.103848053174808
sim_gnss_error_en:
- 0.19775128241683912
- 0.9395008274549165
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
