ublox_latitude: 34.6939579
ublox_longitude: 137.4206406
wit_EKF_rpy:
- 0.14332586637193304
- -0.4525848501677452
- 102.16047162331178
whill_local_position_xyz:
- 54.19658023937648
- 86.82941119722996
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.09324056854462007
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.177777777777779
sim_time: 114.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006040966721497886
- -0.003462780719526294
- 0.01569026914445644
wit_linear_acceleration_xyz:
- 0.021684870422459295
- 0.0436349412614963
- 9.778154357003608
wit_magnetic_field_xyz:
- 6.90540440986368
- -35.95838320088141
- -31.783403470303153
sim_true_position_xy:
- 58.0319020059561
- -115.22572042698174
sim_true_heading: 1.7786015448127515
sim_true_latitude: 34.69396132048488
sim_true_longitude: 137.42063335108475
sim_true_wheel_angular_velo:
- 8.160248507349532
- 8.215907513807169
sim_gnss_error_en:
- 0.6633854595905874
- -0.37462146473116675
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
