ublox_latitude: 34.6948537
ublox_longitude: 137.4207929
wit_EKF_rpy:
- 0.05333328667931539
- 0.17745185764498955
- -71.20343890700745
whill_local_position_xyz:
- 36.67420156220327
- 89.22573449793845
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08859852643429614
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 0.2740740740740741
- 0.2962962962962963
sim_time: 107.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -7.686028952080045e-05
- -0.0019004943267326596
- -0.002481328183736983
wit_linear_acceleration_xyz:
- -0.08596033378789324
- 0.009164991744302424
- 9.817080351216733
wit_magnetic_field_xyz:
- 15.783596162970472
- 22.51178880070216
- -30.72558381601138
sim_true_position_xy:
- 72.57581924264998
- -16.415019999970287
sim_true_heading: -1.243096697776288
sim_true_latitude: 34.694852027713225
sim_true_longitude: 137.42079208960433
sim_true_wheel_angular_velo:
- 0.2862202074186181
- 0.28795063895890005
sim_gnss_error_en:
- 0.07602230603216077
- 0.18326565048614513
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
