ublox_latitude: 34.6947606
ublox_longitude: 137.4205576
wit_EKF_rpy:
- 0.15087080300404568
- 0.12221738745439942
- 107.12755896820845
whill_local_position_xyz:
- 34.212205862009576
- 0.09954796383777846
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.012549925091354639
whill_steering: 0.0
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.814814814814815
- 6.770370370370371
sim_time: 29.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00253239869865708
- -0.0023099223493312938
- -0.0037437420412815055
wit_linear_acceleration_xyz:
- -0.020943112024855253
- 0.02435545926708492
- 9.818127959324507
wit_magnetic_field_xyz:
- 3.3165766166899946
- -35.93111844555102
- -31.390843230679845
sim_true_position_xy:
- 50.84331157803832
- -26.61644558960046
sim_true_heading: 1.867874251289166
sim_true_latitude: 34.694760070437056
sim_true_longitude: 137.4205549012663
sim_true_wheel_angular_velo:
- 6.787699126474833
- 6.780570365058257
sim_gnss_error_en:
- 0.24459557648323804
- 0.05650831990109406
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.81
sim_perturbation: ''
