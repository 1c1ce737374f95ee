ublox_latitude: 34.6942037
ublox_longitude: 137.4206741
wit_EKF_rpy:
- -0.24992984034112037
- 0.28685352342475134
- 17.599401826725366
whill_local_position_xyz:
- 9.573881614116274
- 21.85251002970473
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6256361765182865
whill_steering: 0.05
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.066666666666666
- 8.311111111111112
sim_time: 28.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007833374012728645
- 0.0030445034946551524
- 0.04206515309075679
wit_linear_acceleration_xyz:
- -0.038160394658226654
- 0.00956845012862919
- 9.8412557462293
wit_magnetic_field_xyz:
- 40.95735035034378
- -11.040983907085732
- -31.524435875727
sim_true_position_xy:
- 61.9495878903693
- -88.82342892474718
sim_true_heading: 0.2864024451941729
sim_true_latitude: 34.69419931813958
sim_true_longitude: 137.42067611003006
sim_true_wheel_angular_velo:
- 8.096949765291413
- 8.234684767655972
sim_gnss_error_en:
- -0.1835383709677631
- 0.48507192008249356
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.98
sim_perturbation: ''
