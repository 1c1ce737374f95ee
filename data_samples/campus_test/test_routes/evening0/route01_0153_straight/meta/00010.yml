ublox_latitude: 34.6946586
ublox_longitude: 137.4205516
wit_EKF_rpy:
- 0.20957079800913758
- 0.14979537631582684
- -162.98775562874278
whill_local_position_xyz:
- 39.0686422558789
- 9.454764161052024
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5539479035169734
whill_steering: 0.05
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.222222222222223
- 8.325925925925926
sim_time: 40.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002876068778374839
- -0.0033622671319368668
- 0.05021644887119166
wit_linear_acceleration_xyz:
- -0.0034825377244206025
- 0.10126682449745628
- 9.831819159354358
wit_magnetic_field_xyz:
- -22.73171763387063
- -2.7501599942591843
- -30.092733123993103
sim_true_position_xy:
- 49.067661228933495
- -37.000758622776026
sim_true_heading: -2.8487054753324488
sim_true_latitude: 34.69466646333534
sim_true_longitude: 137.42053552130756
sim_true_wheel_angular_velo:
- 8.179451488431107
- 8.350426297371971
sim_gnss_error_en:
- 1.4692941656181782
- -0.8750637869460512
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.98
sim_perturbation: ''
