ublox_latitude: 34.694803
ublox_longitude: 137.4206231
wit_EKF_rpy:
- 0.03406991142182396
- 0.6270353924921926
- -70.38672211902009
whill_local_position_xyz:
- 20.757171663623353
- 88.57529336847195
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11464836414569352
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.125925925925927
sim_time: 94.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002352742298083281
- -0.0027928267731577527
- 0.03266215910348523
wit_linear_acceleration_xyz:
- -0.05158581939286888
- 0.04462124878837374
- 9.78972241113554
wit_magnetic_field_xyz:
- 16.635153479626513
- 22.172650245693358
- -31.065720992895994
sim_true_position_xy:
- 57.47674916262289
- -21.30704961984711
sim_true_heading: -1.2263424782357708
sim_true_latitude: 34.694807930509775
sim_true_longitude: 137.4206272986213
sim_true_wheel_angular_velo:
- 8.072746417874834
- 8.171787678532345
sim_gnss_error_en:
- -0.3805080106535551
- -0.5502608727938115
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
