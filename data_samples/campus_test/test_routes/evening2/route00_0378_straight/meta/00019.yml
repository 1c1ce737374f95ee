ublox_latitude: 34.6948391
ublox_longitude: 137.4207079
wit_EKF_rpy:
- -0.0012092338977931572
- -0.09276002406932672
- -71.68306489189759
whill_local_position_xyz:
- 28.935945306770616
- 88.66284830758842
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07982193013936105
whill_steering: 0.0
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.014814814814816
- 8.177777777777779
sim_time: 99.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0016502994322123783
- -0.0007004880631135775
- 0.012384291008302477
wit_linear_acceleration_xyz:
- -0.028558264267688625
- 0.018625611767688115
- 9.81252743736553
wit_magnetic_field_xyz:
- 16.226595693615252
- 22.28017981583237
- -30.82849544333166
sim_true_position_xy:
- 65.12889768287364
- -18.81532099154315
sim_true_heading: -1.2518201016435073
sim_true_latitude: 34.69483039121039
sim_true_longitude: 137.42071081401366
sim_true_wheel_angular_velo:
- 8.104589513934144
- 8.15284476609962
sim_gnss_error_en:
- -0.27073578827336586
- 0.9672697568476086
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.96
sim_perturbation: ''
