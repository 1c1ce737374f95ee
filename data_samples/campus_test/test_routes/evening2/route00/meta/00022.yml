ublox_latitude: 34.6957913
ublox_longitude: 137.418583
wit_EKF_rpy:
- 0.05662529334764052
- 0.20705128136597492
- 128.3653972938
whill_local_position_xyz:
- 4.812162359161167
- 0.22180024365932097
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.262831367706155
whill_steering: 0.38
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.644444444444445
- 7.637037037037038
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004279999329341946
- -0.00039707820619137304
- 0.2624388394277744
wit_linear_acceleration_xyz:
- -0.013286304847625222
- 0.2942958180657984
- 9.82596617941369
wit_magnetic_field_xyz:
- -8.103058175795319
- -33.28536675417793
- -31.365252212004627
sim_true_position_xy:
- -130.18579339013152
- 85.67764584691824
sim_true_heading: 2.2409596162411116
sim_true_latitude: 34.69577231460735
sim_true_longitude: 137.41857914170106
sim_true_wheel_angular_velo:
- 6.740712865558755
- 7.60488642533105
sim_gnss_error_en:
- 0.3515184460400487
- 2.1030541679104267
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
