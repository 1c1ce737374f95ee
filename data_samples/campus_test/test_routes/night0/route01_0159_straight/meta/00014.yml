ublox_latitude: 34.6946453
ublox_longitude: 137.4205495
wit_EKF_rpy:
- 0.18159125056289663
- 0.17113226559387698
- -163.54049542702543
whill_local_position_xyz:
- 39.260332891410485
- 12.4267377460997
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.535374489276949
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.348148148148148
- 8.340740740740742
sim_time: 43.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008488828918958754
- 6.661196157224853e-05
- -0.041308156651187214
wit_linear_acceleration_xyz:
- -0.007117148913477999
- -0.023144807633374963
- 9.822862405008927
wit_magnetic_field_xyz:
- -23.994018540561516
- -3.8844413570468603
- -30.06720073056358
sim_true_position_xy:
- 50.04981796137954
- -39.84823549286592
sim_true_heading: -2.863024835076105
sim_true_latitude: 34.69464079531092
sim_true_longitude: 137.4205462403345
sim_true_wheel_angular_velo:
- 8.369221895328772
- 8.229899956235817
sim_gnss_error_en:
- 0.29924976229293904
- 0.49465147934969295
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
