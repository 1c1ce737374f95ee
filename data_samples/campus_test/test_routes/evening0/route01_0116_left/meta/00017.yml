ublox_latitude: 34.6947373
ublox_longitude: 137.4205274
wit_EKF_rpy:
- 0.21278354658340415
- -0.19887347913391462
- 156.36446720787865
whill_local_position_xyz:
- 38.203603259902934
- 1.0543770197451896
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.8471069726661169
whill_steering: 0.37
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.111111111111112
- 7.296296296296297
sim_time: 33.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.003009069913856274
- -0.0023663778561552684
- 0.38997278933243795
wit_linear_acceleration_xyz:
- 0.0007635198175145099
- 0.4309111710757969
- 9.823252809032107
wit_magnetic_field_xyz:
- -19.306870146600634
- -23.260554251636943
- -31.284008293511913
sim_true_position_xy:
- 47.33197226486961
- -28.742167295948608
sim_true_heading: 2.727915575564853
sim_true_latitude: 34.694740908737955
sim_true_longitude: 137.42051657857212
sim_true_wheel_angular_velo:
- 6.0830970185255975
- 7.3424145276386765
sim_gnss_error_en:
- 0.9918606113671743
- -0.40123347598981846
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.37
- 0.81
sim_perturbation: ''
