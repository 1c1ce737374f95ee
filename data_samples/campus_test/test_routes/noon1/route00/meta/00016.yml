ublox_latitude: 34.6957733
ublox_longitude: 137.4186043
wit_EKF_rpy:
- 0.4586242938254469
- 0.18168170036552833
- 115.81299155600423
whill_local_position_xyz:
- 3.23772145298239
- 0.03241130621385874
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.031047625176577897
whill_steering: 0.16
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.044444444444444
- 7.214814814814815
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005266710642688546
- -0.0005497404377269654
- 0.04933330640921465
wit_linear_acceleration_xyz:
- -0.020128647073602866
- 0.12988487651677116
- 9.85153129496781
wit_magnetic_field_xyz:
- -1.5798092576436087
- -35.614470608947045
- -31.916137508650817
sim_true_position_xy:
- -128.803838396658
- 86.47841380456703
sim_true_heading: 2.010297404711741
sim_true_latitude: 34.695779533134
sim_true_longitude: 137.41859422434777
sim_true_wheel_angular_velo:
- 7.071522430559265
- 7.232561118488198
sim_gnss_error_en:
- 0.9247953184791311
- -0.6881642015349457
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
