ublox_latitude: 34.6946533
ublox_longitude: 137.4205457
wit_EKF_rpy:
- 0.16736492591962504
- 0.07266023945595525
- -162.036974964832
whill_local_position_xyz:
- 39.24563000623305
- 11.80256592347742
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5603418448582314
whill_steering: -0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.266666666666667
sim_time: 42.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0015457871362988022
- -0.0005199706422146566
- -0.05509809327684729
wit_linear_acceleration_xyz:
- -0.0013495381986219608
- -0.042416934892214965
- 9.825720258455267
wit_magnetic_field_xyz:
- -23.6124480610757
- -2.5158085372890953
- -30.546186370256127
sim_true_position_xy:
- 49.871924668940316
- -39.25322997057067
sim_true_heading: -2.8380585661719353
sim_true_latitude: 34.6946461588708
sim_true_longitude: 137.42054429885422
sim_true_wheel_angular_velo:
- 8.345194857738582
- 8.166052817823385
sim_gnss_error_en:
- 0.12569799926024372
- 0.7871451679983328
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 1.0
sim_perturbation: ''
