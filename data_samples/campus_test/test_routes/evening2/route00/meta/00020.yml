ublox_latitude: 34.6957915
ublox_longitude: 137.4185891
wit_EKF_rpy:
- 0.025871106558991646
- 0.30736217739619137
- 121.75443514280371
whill_local_position_xyz:
- 4.287284847035562
- 0.11435131605105747
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1479367332274496
whill_steering: 0.31
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.814814814814815
- 7.488888888888889
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0014249508865822346
- -0.0004911256741566485
- 0.1810577089821104
wit_linear_acceleration_xyz:
- -0.030404327448452628
- 0.2020562297361533
- 9.810087826479014
wit_magnetic_field_xyz:
- -5.168742046176864
- -34.210196481444214
- -31.39663138806196
sim_true_position_xy:
- -129.74463631552086
- 85.98544289852593
sim_true_heading: 2.125958598938266
sim_true_latitude: 34.69577508923418
sim_true_longitude: 137.41858395647785
sim_true_wheel_angular_velo:
- 6.882022343614339
- 7.479534662335148
sim_gnss_error_en:
- 0.4704141483693841
- 1.8166965664716823
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
