ublox_latitude: 34.69474
ublox_longitude: 137.4205245
wit_EKF_rpy:
- 0.1309526714584339
- 0.26189627455125597
- 131.27335768838455
whill_local_position_xyz:
- 37.010390663358194
- 0.1497722983662392
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.3738365015784714
whill_steering: 0.38
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.0888888888888895
- 7.0814814814814815
sim_time: 34.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003981675176766177
- -0.0032605139954207654
- 0.3242349040952883
wit_linear_acceleration_xyz:
- -0.03352280626594733
- 0.34146442028612994
- 9.764593265565207
wit_magnetic_field_xyz:
- -9.092523805336949
- -31.912693986277638
- -32.5413650167486
sim_true_position_xy:
- 48.11075958366899
- -27.77182093073365
sim_true_heading: 2.2645982365756527
sim_true_latitude: 34.69474965568319
sim_true_longitude: 137.4205250782698
sim_true_wheel_angular_velo:
- 6.085645218599856
- 7.122655202321863
sim_gnss_error_en:
- -0.054551904455207176
- -1.068170000200897
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.38
- 0.79
sim_perturbation: ''
