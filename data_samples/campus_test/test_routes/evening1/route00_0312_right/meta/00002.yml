ublox_latitude: 34.6946912
ublox_longitude: 137.4204949
wit_EKF_rpy:
- -0.0578910582091603
- 0.22589239629436159
- 19.079263728439866
whill_local_position_xyz:
- 5.755654206002413
- 80.26864251666048
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6418273536005346
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.214814814814815
sim_time: 78.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017308320350620944
- 0.0029206556796222568
- -0.007029129419845352
wit_linear_acceleration_xyz:
- -0.01648078111183575
- -0.02127200581263036
- 9.816647927947173
wit_magnetic_field_xyz:
- 40.62344189857403
- -11.731471282748643
- -32.80640751196018
sim_true_position_xy:
- 44.6634843903924
- -32.58634491345382
sim_true_heading: 0.3028602921455277
sim_true_latitude: 34.6947062563338
sim_true_longitude: 137.42048745463728
sim_true_wheel_angular_velo:
- 8.277520921234563
- 8.247480739858489
sim_gnss_error_en:
- 0.6827918512932509
- -1.6655487647447942
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
