ublox_latitude: 34.6946736
ublox_longitude: 137.4205405
wit_EKF_rpy:
- 0.06775278269850141
- -0.11423474449261513
- -160.47707610243
whill_local_position_xyz:
- 39.30845324022547
- 9.33232696023279
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5840245412797638
whill_steering: 0.02
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.118518518518519
- 8.437037037037037
sim_time: 40.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00148680409228241
- -0.0016403627030380462
- 0.06915606897435865
wit_linear_acceleration_xyz:
- -0.024813656016449928
- 0.09513241331748008
- 9.846032865790919
wit_magnetic_field_xyz:
- -23.5474638608857
- -1.7295051239548436
- -30.500942227209084
sim_true_position_xy:
- 49.05387182868952
- -36.93560555099927
sim_true_heading: -2.814498720621691
sim_true_latitude: 34.69466705064456
sim_true_longitude: 137.42053537081472
sim_true_wheel_angular_velo:
- 8.133046999147355
- 8.348252449630877
sim_gnss_error_en:
- 0.47284554183268446
- 0.7257823240010491
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.97
sim_perturbation: ''
