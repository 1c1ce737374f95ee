ublox_latitude: 34.6947414
ublox_longitude: 137.4205294
wit_EKF_rpy:
- 0.23254670668103594
- -0.1728410805187167
- 126.7664139440362
whill_local_position_xyz:
- 36.77729934191758
- 0.0688305763544985
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.29557683043878513
whill_steering: 0.37
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.133333333333334
- 7.044444444444444
sim_time: 33.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003692484176279323
- -0.0031941438016230743
- 0.29949419990404264
wit_linear_acceleration_xyz:
- -0.003918738952102745
- 0.33443992494956626
- 9.75065138194344
wit_magnetic_field_xyz:
- -6.883919539612726
- -33.051114640895406
- -32.33836836291231
sim_true_position_xy:
- 48.307386138937844
- -27.62104632958553
sim_true_heading: 2.1863442369222437
sim_true_latitude: 34.6947510147996
sim_true_longitude: 137.42052722425018
sim_true_wheel_angular_velo:
- 6.134394729955454
- 7.095426045162316
sim_gnss_error_en:
- 0.19710889153339456
- -1.0717358835065307
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.37
- 0.79
sim_perturbation: ''
