ublox_latitude: 34.6942733
ublox_longitude: 137.4206769
wit_EKF_rpy:
- -0.15479518862518013
- -0.1618968596155178
- -164.15434453979537
whill_local_position_xyz:
- 39.41711622669483
- 54.00898299881114
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5506413449630287
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.333333333333334
sim_time: 78.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002790993328815247
- 0.0022831939910817464
- 0.007975070388778522
wit_linear_acceleration_xyz:
- 0.016588351013138193
- -0.019769087138567697
- 9.802860058007912
wit_magnetic_field_xyz:
- -22.880781246156584
- -3.3249146221404664
- -30.65127326607013
sim_true_position_xy:
- 62.093616484953955
- -79.43899373719701
sim_true_heading: -2.8608397438249904
sim_true_latitude: 34.69428391213897
sim_true_longitude: 137.42067768262956
sim_true_wheel_angular_velo:
- 8.228358944822487
- 8.250716519056855
sim_gnss_error_en:
- -0.07229832303387307
- -1.1734107374022904
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
