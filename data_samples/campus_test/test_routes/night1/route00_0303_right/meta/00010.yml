ublox_latitude: 34.6947184
ublox_longitude: 137.4204795
wit_EKF_rpy:
- -0.07523461761969057
- 0.2227689044204802
- 3.3949076363463293
whill_local_position_xyz:
- 6.304019594130288
- 83.17790580006687
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.3991938409068252
whill_steering: -0.29
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.62962962962963
- 7.977777777777778
sim_time: 78.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012707311826831806
- 0.0018940230037734552
- -0.2168604440994756
wit_linear_acceleration_xyz:
- -0.0161184227584196
- -0.2819867586520001
- 9.861089830571343
wit_magnetic_field_xyz:
- 41.63198312937502
- -3.511287018049175
- -32.37796616380827
sim_true_position_xy:
- 44.08422111900605
- -30.119625593832165
sim_true_heading: 0.07315000593793286
sim_true_latitude: 34.694728492077274
sim_true_longitude: 137.42048113272074
sim_true_wheel_angular_velo:
- 8.639980921682028
- 7.941728933413204
sim_gnss_error_en:
- -0.14726659104329934
- -1.1152376376896154
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.29
- 0.99
sim_perturbation: ''
