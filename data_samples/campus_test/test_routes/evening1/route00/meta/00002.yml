ublox_latitude: 34.6957818
ublox_longitude: 137.4186295
wit_EKF_rpy:
- -0.13650727447994038
- -0.0327575923232443
- 113.84487574962
whill_local_position_xyz:
- 0.05713888748374108
- 9.959640430189599e-06
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0005096739527441559
whill_steering: 0.01
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.488888888888889
- 1.5185185185185186
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00472981508031302
- 0.0026558426657787965
- 0.0060213269715558414
wit_linear_acceleration_xyz:
- 0.46115844091325164
- -0.022220083520988143
- 9.799888063716338
wit_magnetic_field_xyz:
- -0.9152855149023759
- -36.19623040872198
- -33.252828634056385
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
- 0.3310384254915753
- -1.0308815792601316
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
