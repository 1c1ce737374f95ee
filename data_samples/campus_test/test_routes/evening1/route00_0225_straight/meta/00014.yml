ublox_latitude: 34.6944991
ublox_longitude: 137.4205595
wit_EKF_rpy:
- -0.13958859259336165
- 0.009084672549547613
- 21.04954434603312
whill_local_position_xyz:
- 7.220708787639729
- 57.172306716341446
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6682121523801576
whill_steering: -0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.162962962962963
sim_time: 59.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010817686941637982
- 0.0015325466439121739
- -0.0037456475845368386
wit_linear_acceleration_xyz:
- -0.01266420822904255
- -0.030631672200655748
- 9.795140629875041
wit_magnetic_field_xyz:
- 40.94219337784704
- -11.961533714114651
- -33.04358677146805
sim_true_position_xy:
- 51.43371688417248
- -54.78894142224913
sim_true_heading: 0.3310062519895083
sim_true_latitude: 34.69450611541293
sim_true_longitude: 137.42056134320455
sim_true_wheel_angular_velo:
- 8.218143545203466
- 8.197991577992848
sim_gnss_error_en:
- -0.17193977162590918
- -0.7810438783790329
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.98
sim_perturbation: ''
