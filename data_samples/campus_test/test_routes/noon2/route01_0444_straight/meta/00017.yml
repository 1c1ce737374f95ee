ublox_latitude: 34.6939562
ublox_longitude: 137.4206338
wit_EKF_rpy:
- -0.08009783023303212
- -0.3711396348043418
- 102.77482569422068
whill_local_position_xyz:
- 54.80999463007676
- 86.77555732028846
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.08085485135037061
whill_steering: 0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.214814814814815
sim_time: 115.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0001535565354800209
- -0.002011750305207552
- 0.029204383105628638
wit_linear_acceleration_xyz:
- 0.01886284589663516
- 0.02210412719596942
- 9.773104061170663
wit_magnetic_field_xyz:
- 6.149191920046487
- -35.25925214250571
- -32.01810952219504
sim_true_position_xy:
- 57.430833000337415
- -115.35599986193208
sim_true_heading: 1.7909324709351448
sim_true_latitude: 34.69396014614231
sim_true_longitude: 137.42062679110296
sim_true_wheel_angular_velo:
- 8.14641183327776
- 8.24297256708263
sim_gnss_error_en:
- 0.6405529793652546
- -0.44169275361235605
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.98
sim_perturbation: ''
