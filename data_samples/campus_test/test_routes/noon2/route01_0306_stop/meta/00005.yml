ublox_latitude: 34.6942747
ublox_longitude: 137.4206967
wit_EKF_rpy:
- 0.029266331816101887
- -0.2108018998507219
- -163.12330065087195
whill_local_position_xyz:
- 39.5054485906679
- 54.322929802400886
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5352211069800992
whill_steering: 0.02
whill_throttle: 0.76
whill_LR_wheel_angular_velo:
- 3.940740740740741
- 3.9185185185185185
sim_time: 77.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009506550174387952
- -0.0025536674806517236
- 0.007728608486516049
wit_linear_acceleration_xyz:
- 0.21378139645654542
- 0.010043600033681028
- 9.785707917926109
wit_magnetic_field_xyz:
- -22.26183213900953
- -3.1341650416315128
- -30.845329653617295
sim_true_position_xy:
- 62.30460492991632
- -79.90584873083334
sim_true_heading: -2.8710885473195846
sim_true_latitude: 34.69427970376047
sim_true_longitude: 137.42067998529888
sim_true_wheel_angular_velo:
- 3.9061942777248486
- 3.929878803930479
sim_gnss_error_en:
- 1.527198905379205
- -0.5574790953081108
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.76
sim_perturbation: ''
