ublox_latitude: 34.6957652
ublox_longitude: 137.4185866
wit_EKF_rpy:
- 0.1278288332883397
- -0.06534028098715298
- 129.83460816312572
whill_local_position_xyz:
- 4.823079983476758
- 0.23565415640736148
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.2779840053358795
whill_steering: 0.34
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.681481481481482
- 7.540740740740741
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0037928427877314194
- -0.0007831310632881973
- 0.2671873346120464
wit_linear_acceleration_xyz:
- -0.011034054873673345
- 0.3054850084718516
- 9.81068472009172
wit_magnetic_field_xyz:
- -8.361709134607429
- -34.870827668326726
- -30.459034103867513
sim_true_position_xy:
- -130.17724512336687
- 85.66866592050097
sim_true_heading: 2.255541442511605
sim_true_latitude: 34.69577223366081
sim_true_longitude: 137.4185792349989
sim_true_wheel_angular_velo:
- 6.69970715232965
- 7.566110971992669
sim_gnss_error_en:
- 0.6723183981832235
- -0.7835052102690749
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
