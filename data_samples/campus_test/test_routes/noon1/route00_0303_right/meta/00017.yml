ublox_latitude: 34.6947494
ublox_longitude: 137.4204999
wit_EKF_rpy:
- 0.17238250353470733
- 0.14277526238788718
- -20.295670636287433
whill_local_position_xyz:
- 7.795698304509085
- 84.5201608707648
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.9651619830346868
whill_steering: -0.18
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.570370370370371
- 7.844444444444445
sim_time: 80.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0002956796298827373
- -8.736172513598966e-06
- -0.22280230976195564
wit_linear_acceleration_xyz:
- -0.024530236875405342
- -0.24638861962564051
- 9.8439305916538
wit_magnetic_field_xyz:
- 38.162275427804396
- 7.827321827233542
- -31.494884423913824
sim_true_position_xy:
- 44.34622230107441
- -28.28227223735688
sim_true_heading: -0.3439108266778761
sim_true_latitude: 34.69474505449822
sim_true_longitude: 137.42048399228344
sim_true_wheel_angular_velo:
- 8.582116189116936
- 7.868188641465746
sim_gnss_error_en:
- 1.4569075299999772
- 0.47820747888534576
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.18
- 0.98
sim_perturbation: ''
