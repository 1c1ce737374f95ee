ublox_latitude: 34.6957743
ublox_longitude: 137.4186066
wit_EKF_rpy:
- -0.01023494427762294
- -0.2316421009405299
- 114.40394487283564
whill_local_position_xyz:
- 2.669927806848764
- 0.00820720005859388
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.008879489616659549
whill_steering: 0.06
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.02962962962963
- 7.111111111111112
sim_time: 3.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0022354798823581833
- 0.0018170908373708495
- 0.027218267889914525
wit_linear_acceleration_xyz:
- 0.017421835318063402
- 0.02564154389712916
- 9.805751021388442
wit_magnetic_field_xyz:
- -0.5242850994394537
- -36.01691907496298
- -32.759717934603856
sim_true_position_xy:
- -128.29051240378487
- 86.72767322098812
sim_true_heading: 1.9873204744822726
sim_true_latitude: 34.695781780094265
sim_true_longitude: 137.41859982679193
sim_true_wheel_angular_velo:
- 7.05868753105207
- 7.142269846871517
sim_gnss_error_en:
- 0.6214951669553219
- -0.8327699826130621
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
