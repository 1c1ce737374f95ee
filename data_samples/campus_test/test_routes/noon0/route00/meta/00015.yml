ublox_latitude: 34.6957731
ublox_longitude: 137.4186083
wit_EKF_rpy:
- -0.017583388431787014
- 0.00993760035234035
- 115.21346225064858
whill_local_position_xyz:
- 2.9727116491347796
- 0.02732067261432956
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.022540362728192986
whill_steering: 0.1
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.125925925925926
- 7.22962962962963
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007228450682326454
- -0.0013116909122814647
- 0.024490761437754992
wit_linear_acceleration_xyz:
- -0.0017059719484874927
- 0.022106001097973206
- 9.835874211831488
wit_magnetic_field_xyz:
- -1.5638814864826738
- -35.930437939951176
- -31.538937042387765
sim_true_position_xy:
- -128.55770351530353
- 86.5934218645153
sim_true_heading: 1.9999932782236085
sim_true_latitude: 34.695780569880554
sim_true_longitude: 137.41859691066657
sim_true_wheel_angular_velo:
- 7.143481866581472
- 7.226142562447123
sim_gnss_error_en:
- 1.0456513370377203
- -0.8281656052631049
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
