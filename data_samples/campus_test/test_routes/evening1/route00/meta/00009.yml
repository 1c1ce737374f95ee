ublox_latitude: 34.695778
ublox_longitude: 137.418619
wit_EKF_rpy:
- -0.08750180194937932
- 0.13124108820711375
- 113.9921578568494
whill_local_position_xyz:
- 1.3682124989764313
- 0.004853240088205866
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.002449252839823182
whill_steering: 0.0
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.703703703703704
- 6.681481481481482
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0036345249837804847
- 0.0022444145426783117
- -0.003371712731130073
wit_linear_acceleration_xyz:
- 0.09975134212813115
- -0.019660569981817005
- 9.810059149778445
wit_magnetic_field_xyz:
- -0.6522920433203717
- -36.63577052130069
- -32.457559447560975
sim_true_position_xy:
- -127.09410699913825
- 87.24790776823001
sim_true_heading: 1.9809780076826522
sim_true_latitude: 34.695786469786796
sim_true_longitude: 137.4186128843807
sim_true_wheel_angular_velo:
- 6.70840029982348
- 6.69247577190757
sim_gnss_error_en:
- 0.5590621219134251
- -0.9405965222272907
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
