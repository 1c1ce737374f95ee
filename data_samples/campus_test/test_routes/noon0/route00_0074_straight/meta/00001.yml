ublox_latitude: 34.6940897
ublox_longitude: 137.4207231
wit_EKF_rpy:
- 0.20603741309192172
- -0.19198899784634207
- 16.99070267225536
whill_local_position_xyz:
- 10.310677116502006
- 9.343378297398539
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6241104126685144
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.066666666666666
- 8.214814814814815
sim_time: 18.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002747565032465638
- -0.0014603632722964936
- 0.04859286465079351
wit_linear_acceleration_xyz:
- -0.00041934764027889374
- 0.09431965658227967
- 9.822506690407756
wit_magnetic_field_xyz:
- 40.4048163681999
- -10.592560100496286
- -31.769302455129573
sim_true_position_xy:
- 65.56965190534787
- -100.76263680200672
sim_true_heading: 0.28435767394680944
sim_true_latitude: 34.69409169444557
sim_true_longitude: 137.4207156180281
sim_true_wheel_angular_velo:
- 8.087009957382236
- 8.235650406399392
sim_gnss_error_en:
- 0.6869670732468779
- -0.2249715305585005
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
