ublox_latitude: 34.6948142
ublox_longitude: 137.4206632
wit_EKF_rpy:
- 0.19504602722606953
- 0.17350141723687715
- -73.72724099977327
whill_local_position_xyz:
- 24.442953866517506
- 88.91816884773236
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05379101265183153
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.318518518518518
- 8.207407407407407
sim_time: 97.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0011059666601476862
- -0.002036283227341602
- 0.0038574939656834074
wit_linear_acceleration_xyz:
- -0.05195285728070887
- 0.03720681892262975
- 9.817930373814455
wit_magnetic_field_xyz:
- 15.173909593368794
- 23.308828940380025
- -31.56944126699395
sim_true_position_xy:
- 60.986725179357684
- -20.13357834857423
sim_true_heading: -1.2871844041607283
sim_true_latitude: 34.694818508314405
sim_true_longitude: 137.42066560642434
sim_true_wheel_angular_velo:
- 8.266117570301338
- 8.276315769225294
sim_gnss_error_en:
- -0.21802776624875567
- -0.476055470028543
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
