ublox_latitude: 34.6947313
ublox_longitude: 137.4205154
wit_EKF_rpy:
- 0.20418123489344264
- -0.15659414992960036
- 162.56172069158077
whill_local_position_xyz:
- 38.182600892609656
- 1.021610026809213
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.9179531409783214
whill_steering: 0.35
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 5.985185185185186
- 7.111111111111112
sim_time: 35.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002459830429104223
- -0.0015785855404580166
- 0.3764676801330755
wit_linear_acceleration_xyz:
- 0.004496636767667525
- 0.403580046286671
- 9.775999434232679
wit_magnetic_field_xyz:
- -19.78906923790086
- -20.563244411180577
- -31.709191058563373
sim_true_position_xy:
- 47.26872544780962
- -28.973581816166206
sim_true_heading: 2.8089764864274223
sim_true_latitude: 34.69473882270376
sim_true_longitude: 137.4205158882868
sim_true_wheel_angular_velo:
- 5.986635776405435
- 7.186961760917992
sim_gnss_error_en:
- -0.048187744597330745
- -0.8360996275635333
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.35
- 0.79
sim_perturbation: ''
