ublox_latitude: 34.6957551
ublox_longitude: 137.4185837
wit_EKF_rpy:
- 0.1798352664702045
- 0.4091095925568258
- 132.67267202022774
whill_local_position_xyz:
- 5.092996151066735
- 0.35259821504706185
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.35285644893931967
whill_steering: 0.4
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.7629629629629635
- 7.7629629629629635
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013471661130934664
- -0.001696835583469939
- 0.3122195892096827
wit_linear_acceleration_xyz:
- -0.0033969130539564995
- 0.3682537565622775
- 9.812186006967824
wit_magnetic_field_xyz:
- -10.712775569782965
- -32.72882855178877
- -31.538077994516996
sim_true_position_xy:
- -130.37277230814112
- 85.45801270936524
sim_true_heading: 2.3305406967876223
sim_true_latitude: 34.695770334747536
sim_true_longitude: 137.41857710103193
sim_true_wheel_angular_velo:
- 6.746030005553702
- 7.7457711357445636
sim_gnss_error_en:
- 0.6067042217644878
- -1.6859529279704568
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
