ublox_latitude: 34.6947508
ublox_longitude: 137.4205149
wit_EKF_rpy:
- 0.21821445504309187
- 0.0927649513456905
- 155.79797722840036
whill_local_position_xyz:
- 38.43468440823913
- 0.9120004580118939
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.8084528836939759
whill_steering: 0.39
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.125925925925926
- 7.437037037037038
sim_time: 33.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00020304056993441307
- -0.00013661513819533135
- 0.38749631557896747
wit_linear_acceleration_xyz:
- -0.027030700417468558
- 0.43018985006041105
- 9.832569880891358
wit_magnetic_field_xyz:
- -19.198188702716035
- -23.68295626471058
- -30.805996492216742
sim_true_position_xy:
- 47.29930491129468
- -28.708483243541444
sim_true_heading: 2.69245263964563
sim_true_latitude: 34.69474121237722
sim_true_longitude: 137.42051622204428
sim_true_wheel_angular_velo:
- 6.131157196800668
- 7.36627703081625
sim_gnss_error_en:
- -0.12146465286813299
- 1.0654477947100203
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.39
- 0.81
sim_perturbation: ''
