ublox_latitude: 34.6942776
ublox_longitude: 137.4206731
wit_EKF_rpy:
- 0.08462144888984598
- -0.24599850296189824
- -162.3764148042917
whill_local_position_xyz:
- 39.836971126048226
- 54.01453222219781
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5694027557513324
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 4.607407407407408
- 4.577777777777778
sim_time: 77.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00038190355946806357
- 0.0030586618369742506
- 0.024272360194655215
wit_linear_acceleration_xyz:
- -0.8466716563505207
- 0.031184527996064502
- 9.832790511959496
wit_magnetic_field_xyz:
- -23.094549570132717
- -2.1807871457673813
- -31.335843705182437
sim_true_position_xy:
- 62.09275082650704
- -79.38041807053371
sim_true_heading: -2.830491309670285
sim_true_latitude: 34.694284440156984
sim_true_longitude: 137.42067767318616
sim_true_wheel_angular_velo:
- 4.537030155348075
- 4.610862747424122
sim_gnss_error_en:
- -0.42220867219699476
- -0.7546805261758305
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
