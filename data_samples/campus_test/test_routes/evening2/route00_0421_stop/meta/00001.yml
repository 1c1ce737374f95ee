ublox_latitude: 34.6948551
ublox_longitude: 137.4207902
wit_EKF_rpy:
- 0.12930046820876448
- -0.35261263519438807
- -71.49559368119205
whill_local_position_xyz:
- 36.25143502725897
- 89.18930948908505
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08306052988466595
whill_steering: 0.0
whill_throttle: 0.11
whill_LR_wheel_angular_velo:
- 4.7555555555555555
- 4.851851851851852
sim_time: 105.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0011814859168628455
- -0.0017975531412169348
- 0.005953854642733741
wit_linear_acceleration_xyz:
- -0.38403917807513727
- 0.028683712014146337
- 9.815060410305144
wit_magnetic_field_xyz:
- 16.361024923251502
- 22.052601170014476
- -30.0319595374052
sim_true_position_xy:
- 72.1556527352573
- -16.556548906397374
sim_true_heading: -1.2487680528446095
sim_true_latitude: 34.69485075196065
sim_true_longitude: 137.4207875039117
sim_true_wheel_angular_velo:
- 4.815408892036574
- 4.847386550607901
sim_gnss_error_en:
- 0.2482885412731209
- 0.4773222911210976
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.11
sim_perturbation: ''
