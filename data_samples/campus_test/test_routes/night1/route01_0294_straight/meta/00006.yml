ublox_latitude: 34.6942881
ublox_longitude: 137.4206649
wit_EKF_rpy:
- 0.07262749979929553
- -0.0700806172702148
- -164.06795178626297
whill_local_position_xyz:
- 39.481822316628566
- 51.42235114934631
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5603939690921345
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.222222222222223
sim_time: 75.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0026827739938438265
- 0.0008436382007118301
- -0.011930189725129447
wit_linear_acceleration_xyz:
- 0.023119708339173213
- -0.0009273338587009357
- 9.817850783227465
wit_magnetic_field_xyz:
- -22.944917264146184
- -3.3286675592553983
- -30.633101988509292
sim_true_position_xy:
- 61.472890844538355
- -77.28294862005266
sim_true_heading: -2.845862938035968
sim_true_latitude: 34.69430334738943
sim_true_longitude: 137.42067090825776
sim_true_wheel_angular_velo:
- 8.281982489635677
- 8.251130432995396
sim_gnss_error_en:
- -0.5470138073249768
- -1.6916926763101992
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
