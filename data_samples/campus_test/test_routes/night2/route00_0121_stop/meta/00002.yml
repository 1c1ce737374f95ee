ublox_latitude: 34.6942051
ublox_longitude: 137.420662
wit_EKF_rpy:
- 0.22406133140868706
- 0.6771379229302494
- 15.875273366601308
whill_local_position_xyz:
- 9.389471058519609
- 23.829752152836917
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6323748731081937
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 3.651851851851852
- 3.614814814814815
sim_time: 30.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002723833454255474
- -0.004981440401515094
- 0.0012631396522987451
wit_linear_acceleration_xyz:
- -0.7048704465674132
- 0.038052059349185485
- 9.813205453960185
wit_magnetic_field_xyz:
- 41.620707042489435
- -10.012647993811063
- -32.47699481198478
sim_true_position_xy:
- 61.289090636034274
- -86.87960774522398
sim_true_heading: 0.29487062066661984
sim_true_latitude: 34.694216840344765
sim_true_longitude: 137.42066890158685
sim_true_wheel_angular_velo:
- 3.6169859157863993
- 3.6162239822978326
sim_gnss_error_en:
- -0.6328394025275171
- -1.3054651558780175
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
