ublox_latitude: 34.6948339
ublox_longitude: 137.4206811
wit_EKF_rpy:
- 0.0010053360819919047
- 0.139317433254708
- -73.04733339353474
whill_local_position_xyz:
- 26.787817254038245
- 88.51970653733814
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.056575499655124685
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.303703703703704
sim_time: 97.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00013059363077224436
- -0.0014149040539073443
- 0.0004262051950631692
wit_linear_acceleration_xyz:
- 0.009487215200950165
- 0.004534004155015533
- 9.806950946092359
wit_magnetic_field_xyz:
- 15.653069002816748
- 22.523653680413513
- -30.010541742493263
sim_true_position_xy:
- 63.06609419934774
- -19.46636512175488
sim_true_heading: -1.2751366676230416
sim_true_latitude: 34.694824522640424
sim_true_longitude: 137.42068830061578
sim_true_wheel_angular_velo:
- 8.268594001704303
- 8.281204272427308
sim_gnss_error_en:
- -0.6617074063150095
- 1.0386766312286162
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
