ublox_latitude: 34.6939656
ublox_longitude: 137.4206354
wit_EKF_rpy:
- 0.1299253718798685
- -0.42475194438546854
- 100.99821368527351
whill_local_position_xyz:
- 55.60412182895463
- 86.14753582684217
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.16116863568300008
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.207407407407407
sim_time: 116.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002108843244354187
- -0.0019087891430000642
- -0.024988853759290913
wit_linear_acceleration_xyz:
- 0.017072952332696054
- -0.008071325976881358
- 9.796824002474995
wit_magnetic_field_xyz:
- 7.272021563987032
- -35.81841454444321
- -31.318026799991493
sim_true_position_xy:
- 58.28003429298411
- -115.2239063237806
sim_true_heading: 1.747972198800829
sim_true_latitude: 34.693961336823634
sim_true_longitude: 137.42063605916178
sim_true_wheel_angular_velo:
- 8.260315521001711
- 8.185997706189568
sim_gnss_error_en:
- -0.058314062447756415
- 0.47750148812017734
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
