ublox_latitude: 34.6957821
ublox_longitude: 137.418637
wit_EKF_rpy:
- 0.1730202441643648
- -0.1509455167332716
- 114.02113140309856
whill_local_position_xyz:
- 0.05738888629992267
- 1.4603163635452196e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0005468596367587293
whill_steering: 0.0
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.4962962962962965
- 1.511111111111111
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0020315037171614973
- 0.0003874344234808166
- 0.00353929452105722
wit_linear_acceleration_xyz:
- 0.4814313880069925
- 0.0304184403722883
- 9.821860451099843
wit_magnetic_field_xyz:
- -0.7141312977337485
- -36.10616233771835
- -31.82372782864379
sim_true_position_xy:
- -125.90667839558351
- 87.76562664818867
sim_true_heading: 1.978447602479621
sim_true_latitude: 34.69579113679988
sim_true_longitude: 137.4186258439978
sim_true_wheel_angular_velo:
- 1.5048164522373362
- 1.5157207520709222
sim_gnss_error_en:
- 1.0224434234644664
- -0.9975679252332185
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
