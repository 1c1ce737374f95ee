ublox_latitude: 34.6947338
ublox_longitude: 137.4204788
wit_EKF_rpy:
- 0.019345049306617533
- 0.360871739766213
- -15.069776253221116
whill_local_position_xyz:
- 6.797927873488114
- 84.63384036237912
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.0768009574680135
whill_steering: -0.23
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.614814814814816
- 7.822222222222223
sim_time: 79.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0009211951168594482
- 0.0024302912349699678
- -0.26912692680417166
wit_linear_acceleration_xyz:
- 0.004638477712322153
- -0.3273938607589522
- 9.848114575581079
wit_magnetic_field_xyz:
- 39.66602005384514
- 5.457375611351833
- -32.492845502284055
sim_true_position_xy:
- 44.21006883579684
- -28.58936100584753
sim_true_heading: -0.2488147832894132
sim_true_latitude: 34.69474228631752
sim_true_longitude: 137.4204825062958
sim_true_wheel_angular_velo:
- 8.634102049320159
- 7.772995603597173
sim_gnss_error_en:
- -0.34157117927353386
- -0.940840978881756
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.23
- 0.99
sim_perturbation: ''
