ublox_latitude: 34.6944903
ublox_longitude: 137.4205738
wit_EKF_rpy:
- 0.38358213352926906
- -0.2224259515921957
- 15.36773892670053
whill_local_position_xyz:
- 8.01883623937289
- 55.43440022601685
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5947390490951907
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.125925925925927
- 8.192592592592593
sim_time: 56.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013238096394814066
- 0.0018109348508441813
- 0.02638681249845122
wit_linear_acceleration_xyz:
- -0.0062716091466989195
- 0.09651639876185011
- 9.83285600666064
wit_magnetic_field_xyz:
- 41.315216229628255
- -9.857480954037719
- -32.49853074385164
sim_true_position_xy:
- 51.99430557564751
- -56.4509610014725
sim_true_heading: 0.27698484408446244
sim_true_latitude: 34.69449113346091
sim_true_longitude: 137.42056746131954
sim_true_wheel_angular_velo:
- 8.14525995387047
- 8.226555495486789
sim_gnss_error_en:
- 0.5774941908901811
- -0.0919566550269625
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
