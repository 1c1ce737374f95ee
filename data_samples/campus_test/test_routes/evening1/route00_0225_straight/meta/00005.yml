ublox_latitude: 34.6944777
ublox_longitude: 137.4205741
wit_EKF_rpy:
- -0.12376152052552566
- 0.2301001423998046
- 18.98013160106443
whill_local_position_xyz:
- 7.45324800984695
- 54.42171861036003
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.631804801532385
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.214814814814815
sim_time: 57.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003586262763608704
- 0.0011970936499192811
- 0.0203641678175081
wit_linear_acceleration_xyz:
- -0.03933100281712932
- 0.001736857817745699
- 9.79348847733014
wit_magnetic_field_xyz:
- 40.71822242453087
- -10.890777910783745
- -32.678227428080845
sim_true_position_xy:
- 52.300182168936814
- -57.41927937811776
sim_true_heading: 0.2951401511046221
sim_true_latitude: 34.694482404744264
sim_true_longitude: 137.4205707995701
sim_true_wheel_angular_velo:
- 8.185066671599584
- 8.249533909108365
sim_gnss_error_en:
- 0.30624217169516993
- -0.5241388973101173
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
