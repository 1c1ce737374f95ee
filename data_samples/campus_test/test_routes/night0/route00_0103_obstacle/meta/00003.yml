ublox_latitude: 34.694179
ublox_longitude: 137.4206797
wit_EKF_rpy:
- -0.2525210998778087
- 0.1331501969375716
- 16.84776482582439
whill_local_position_xyz:
- 9.65794230712899
- 19.099141481672635
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6128216049464592
whill_steering: -0.02
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.11111111111111
- 8.081481481481482
sim_time: 26.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008234751367571279
- 0.0032154191263059143
- -0.04428703670963058
wit_linear_acceleration_xyz:
- -0.034045087551483263
- -0.09630944522023466
- 9.868591712015494
wit_magnetic_field_xyz:
- 41.52572708762913
- -10.248021793498518
- -31.30850350250404
sim_true_position_xy:
- 62.66172604056865
- -91.47745585722694
sim_true_heading: 0.27360909885278906
sim_true_latitude: 34.694175393931005
sim_true_longitude: 137.42068388201966
sim_true_wheel_angular_velo:
- 8.144860304135898
- 8.00415982032116
sim_gnss_error_en:
- -0.3817951930067634
- 0.4054397276526761
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.97
sim_perturbation: ''
