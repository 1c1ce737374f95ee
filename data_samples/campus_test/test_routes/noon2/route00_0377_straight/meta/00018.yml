ublox_latitude: 34.6948352
ublox_longitude: 137.4207206
wit_EKF_rpy:
- 0.2630613205726848
- -0.24126420545615118
- -74.01804902998151
whill_local_position_xyz:
- 27.636153592614285
- 89.75004605273763
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09905419580045358
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.192592592592593
sim_time: 98.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001596518908610611
- -0.002516165916797217
- 0.005232334656982193
wit_linear_acceleration_xyz:
- 0.019062040497428163
- 0.052837454241622055
- 9.804086345390758
wit_magnetic_field_xyz:
- 15.087142596212146
- 21.97001895618552
- -31.36153615661014
sim_true_position_xy:
- 64.69496102843172
- -18.945504360592192
sim_true_heading: -1.267904308709869
sim_true_latitude: 34.69482921772756
sim_true_longitude: 137.42070607803748
sim_true_wheel_angular_velo:
- 8.175748468170788
- 8.203119491356858
sim_gnss_error_en:
- 1.3330084754168408
- 0.6581077952830832
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
