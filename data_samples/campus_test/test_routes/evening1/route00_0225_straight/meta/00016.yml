ublox_latitude: 34.6945046
ublox_longitude: 137.4205647
wit_EKF_rpy:
- -0.0014280698994343802
- 0.18459129646930042
- 20.567233511378074
whill_local_position_xyz:
- 7.163353806269355
- 57.781946004958364
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6594757723320195
whill_steering: -0.04
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.096296296296297
sim_time: 60.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0029480765617460325
- 0.0028847646272457746
- -0.02347438797037733
wit_linear_acceleration_xyz:
- -0.04270181084660793
- -0.031090104964550717
- 9.805486707153488
wit_magnetic_field_xyz:
- 40.27567747132884
- -12.448778898787277
- -32.84046891039048
sim_true_position_xy:
- 51.23618849634502
- -54.2075447607252
sim_true_heading: 0.32243952779227847
sim_true_latitude: 34.69451135629996
sim_true_longitude: 137.42055918743188
sim_true_wheel_angular_velo:
- 8.196827526363881
- 8.115698088205159
sim_gnss_error_en:
- 0.5067043567127849
- -0.7481907509434024
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.97
sim_perturbation: ''
