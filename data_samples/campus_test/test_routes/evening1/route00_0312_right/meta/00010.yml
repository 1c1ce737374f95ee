ublox_latitude: 34.6947157
ublox_longitude: 137.4204863
wit_EKF_rpy:
- -0.1102966917811009
- -0.054730928326410334
- 6.915037784179569
whill_local_position_xyz:
- 5.744010889374702
- 82.73437204950395
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4301992516723956
whill_steering: -0.29
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.577777777777778
- 7.814814814814815
sim_time: 80.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003406140197437684
- 0.003971991215753154
- -0.2274842861732382
wit_linear_acceleration_xyz:
- -0.012841612314400671
- -0.30126025476861035
- 9.820191508991837
wit_magnetic_field_xyz:
- 42.030325869597554
- -5.046774243959207
- -32.39043225299192
sim_true_position_xy:
- 44.08416096787761
- -30.181685375934475
sim_true_heading: 0.09097228863469375
sim_true_latitude: 34.69472793265254
sim_true_longitude: 137.420481132061
sim_true_wheel_angular_velo:
- 8.59682392863565
- 7.85685309931735
sim_gnss_error_en:
- 0.47546428525137346
- -1.3574320847828707
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.29
- 0.98
sim_perturbation: ''
