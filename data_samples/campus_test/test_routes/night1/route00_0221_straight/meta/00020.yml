ublox_latitude: 34.6945249
ublox_longitude: 137.4205524
wit_EKF_rpy:
- -0.007233110659586681
- 0.07940350913543986
- 15.010767018816098
whill_local_position_xyz:
- 7.314605748803976
- 60.89907273324323
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6071311707002873
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.266666666666667
sim_time: 60.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.000252650195667409
- 0.0018902628134247815
- -0.006776115935155545
wit_linear_acceleration_xyz:
- -0.024747128824983207
- -0.008768059757342652
- 9.839436146780212
wit_magnetic_field_xyz:
- 41.00253975519835
- -9.694442488730164
- -32.75650052893527
sim_true_position_xy:
- 50.42120020517051
- -51.469811374272005
sim_true_heading: 0.2776607722616973
sim_true_latitude: 34.694536035058455
sim_true_longitude: 137.42055029288184
sim_true_wheel_angular_velo:
- 8.256528504672469
- 8.240885762676905
sim_gnss_error_en:
- 0.19421647738226358
- -1.2349183754871096
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
