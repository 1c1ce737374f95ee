ublox_latitude: 34.6957988
ublox_longitude: 137.4186097
wit_EKF_rpy:
- 0.10943746667996336
- -0.1976249223847141
- 113.90428870579154
whill_local_position_xyz:
- 2.41536603349869
- 0.011522134401251938
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.014161935409515209
whill_steering: 0.04
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.0
- 7.148148148148149
sim_time: 3.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012785429843195813
- -0.001330996900208305
- 0.007592393416333906
wit_linear_acceleration_xyz:
- 0.045011687068548176
- 0.028812424189759295
- 9.82846017650491
wit_magnetic_field_xyz:
- -1.2722772439494014
- -35.85047937063436
- -31.870501046654493
sim_true_position_xy:
- -128.05898120207792
- 86.8249536970934
sim_true_heading: 1.9920801868476854
sim_true_latitude: 34.69578265703734
sim_true_longitude: 137.4186023537278
sim_true_wheel_angular_velo:
- 7.096882864091891
- 7.128413380629128
sim_gnss_error_en:
- 0.6687759355857055
- 1.786662416126776
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
