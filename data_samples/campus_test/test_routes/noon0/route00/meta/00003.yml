ublox_latitude: 34.695782
ublox_longitude: 137.4186376
wit_EKF_rpy:
- 0.04669831935575682
- -0.24775462826076933
- 113.95600192467633
whill_local_position_xyz:
- 0.14211107229135558
- 9.15209419418829e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.001206647044662219
whill_steering: 0.0
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.688888888888889
- 2.6814814814814816
sim_time: 0.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006970510190764979
- -0.0005954397087595949
- 0.004643953302759887
wit_linear_acceleration_xyz:
- 0.6092478951674878
- 0.009544354471391538
- 9.847277850066067
wit_magnetic_field_xyz:
- 0.039475798228072234
- -36.470347904073314
- -31.85331134393612
sim_true_position_xy:
- -125.98054657866771
- 87.73369182842991
sim_true_heading: 1.9791443041682584
sim_true_latitude: 34.69579084892118
sim_true_longitude: 137.41862503779902
sim_true_wheel_angular_velo:
- 2.6958329953067186
- 2.7030215528009056
sim_gnss_error_en:
- 1.1549072877572566
- -0.9839340279884088
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
