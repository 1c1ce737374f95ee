ublox_latitude: 34.6946383
ublox_longitude: 137.4205574
wit_EKF_rpy:
- 0.20932744369485853
- 0.3701852661572264
- -164.45027902942073
whill_local_position_xyz:
- 39.303182516535145
- 13.361774674751318
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5203721040336229
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.22962962962963
- 8.355555555555556
sim_time: 44.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0015083390710495474
- -0.0010919561572957854
- 0.002703578080498266
wit_linear_acceleration_xyz:
- -0.030074388326238585
- 0.03661795598989218
- 9.813788862218898
wit_magnetic_field_xyz:
- -23.577635751183916
- -4.088478697945855
- -30.254977211493035
sim_true_position_xy:
- 50.29643733328849
- -40.745695760973554
sim_true_heading: -2.877992750649373
sim_true_latitude: 34.69463270533339
sim_true_longitude: 137.4205489318682
sim_true_wheel_angular_velo:
- 8.232216023507927
- 8.239389634139068
sim_gnss_error_en:
- 0.7737206881798186
- 0.617569853099673
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
