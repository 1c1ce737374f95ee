ublox_latitude: 34.6957646
ublox_longitude: 137.4185921
wit_EKF_rpy:
- 0.05518992434793914
- 0.24040351170898377
- 122.2931898789768
whill_local_position_xyz:
- 4.279885689178804
- 0.10222867749201162
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.15067056266220702
whill_steering: 0.31
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.881481481481481
- 7.503703703703704
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0037273228288663236
- 0.003250929246198274
- 0.19303008669670113
wit_linear_acceleration_xyz:
- -0.030011913140791886
- 0.21514919899754523
- 9.80085853893765
wit_magnetic_field_xyz:
- -5.339084526344388
- -35.26831482867165
- -32.664154711066345
sim_true_position_xy:
- -129.73518016346387
- 86.00130486791647
sim_true_heading: 2.1290037819231244
sim_true_latitude: 34.69577523221971
sim_true_longitude: 137.41858405968065
sim_true_wheel_angular_velo:
- 6.898694257838442
- 7.519965600640001
sim_gnss_error_en:
- 0.7397773063312978
- -1.1846847587533114
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
