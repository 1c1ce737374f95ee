ublox_latitude: 34.6941928
ublox_longitude: 137.4206866
wit_EKF_rpy:
- -0.03284784295562575
- 0.2665737994427571
- 19.091381793847464
whill_local_position_xyz:
- 9.522981739427587
- 20.70837027956013
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6549720160595476
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.088888888888889
- 8.118518518518519
sim_time: 28.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0025320757386794244
- -0.0005385730464576352
- 0.014754425261701471
wit_linear_acceleration_xyz:
- -0.0346226383390807
- 0.011575505724768155
- 9.82966627780837
wit_magnetic_field_xyz:
- 40.80078157839196
- -11.341716296895855
- -31.641584866185013
sim_true_position_xy:
- 62.20232137458335
- -89.86083132608482
sim_true_heading: 0.31393097190778096
sim_true_latitude: 34.694189966679424
sim_true_longitude: 137.4206788682552
sim_true_wheel_angular_velo:
- 8.080896800047753
- 8.125146326606401
sim_gnss_error_en:
- 0.7051829918136233
- 0.3194088754952995
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
