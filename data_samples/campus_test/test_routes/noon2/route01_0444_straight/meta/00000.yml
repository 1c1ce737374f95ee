ublox_latitude: 34.6939724
ublox_longitude: 137.4206891
wit_EKF_rpy:
- 0.0899749101547759
- -0.3536015524459722
- 106.65300558172119
whill_local_position_xyz:
- 49.54872239115666
- 87.08646129140035
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.022965633861845216
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.311111111111112
sim_time: 111.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001164566539344947
- -0.003910479647575346
- 0.04739278780247443
wit_linear_acceleration_xyz:
- 0.01587197533875125
- 0.07436971196393265
- 9.77322675346185
wit_magnetic_field_xyz:
- 4.134987978106624
- -35.94913837348406
- -32.500291893163144
sim_true_position_xy:
- 62.54063801601919
- -114.09410500429154
sim_true_heading: 1.8492395150115373
sim_true_latitude: 34.6939715209278
sim_true_longitude: 137.4206825588068
sim_true_wheel_angular_velo:
- 8.200698634832728
- 8.346288466896842
sim_gnss_error_en:
- 0.6002075651882083
- 0.09952632102494297
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
