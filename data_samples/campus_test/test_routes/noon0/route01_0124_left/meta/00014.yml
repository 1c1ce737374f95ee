ublox_latitude: 34.6947384
ublox_longitude: 137.4205205
wit_EKF_rpy:
- 0.1706445574059657
- -0.3105740022688649
- 141.13023689960585
whill_local_position_xyz:
- 37.45167110197504
- 0.3673094072040656
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.5452142350029802
whill_steering: 0.39
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.0
- 7.111111111111112
sim_time: 34.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003297684487488385
- -0.0027462746499108278
- 0.36065663693043276
wit_linear_acceleration_xyz:
- 0.008603471015439706
- 0.3827051323684123
- 9.78632595460426
wit_magnetic_field_xyz:
- -13.77150859943823
- -29.084718645350005
- -32.05631793148487
sim_true_position_xy:
- 47.75875226754335
- -28.118702479606345
sim_true_heading: 2.4360784411325556
sim_true_latitude: 34.694746528809524
sim_true_longitude: 137.42052123646107
sim_true_wheel_angular_velo:
- 6.01782253113041
- 7.166938090548927
sim_gnss_error_en:
- -0.06550847771005897
- -0.897072597918464
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.39
- 0.8
sim_perturbation: ''
