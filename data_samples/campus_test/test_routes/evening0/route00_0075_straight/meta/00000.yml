ublox_latitude: 34.6940881
ublox_longitude: 137.420726
wit_EKF_rpy:
- 0.13074251302737008
- -0.02282153466185595
- 21.379634931119085
whill_local_position_xyz:
- 10.371767853234438
- 9.588440641447068
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.664452787857986
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.318518518518518
sim_time: 18.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0004961774436907723
- -0.0016560477525317814
- 0.04383639699280425
wit_linear_acceleration_xyz:
- -0.01830653425049487
- 0.07605724022816085
- 9.830706042675084
wit_magnetic_field_xyz:
- 41.5561669260136
- -12.518664581937195
- -31.26901005524749
sim_true_position_xy:
- 65.5481759783258
- -100.52871086475731
sim_true_heading: 0.3270584066373807
sim_true_latitude: 34.69409380312293
sim_true_longitude: 137.420715383661
sim_true_wheel_angular_velo:
- 8.18874611144553
- 8.322982652779654
sim_gnss_error_en:
- 0.9755106393167858
- -0.6316907826757667
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
