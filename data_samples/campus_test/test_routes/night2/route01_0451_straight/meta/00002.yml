ublox_latitude: 34.6939749
ublox_longitude: 137.4206787
wit_EKF_rpy:
- -0.11760836247206644
- -0.05817325417788651
- 107.69370856364571
whill_local_position_xyz:
- 51.60707995640314
- 86.46901629142403
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.04620402814700163
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.11111111111111
- 8.28888888888889
sim_time: 113.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017647995819888233
- -0.0011843241267530738
- 0.04207865470457762
wit_linear_acceleration_xyz:
- -0.001175048321507056
- 0.03229446382531597
- 9.786165067051586
wit_magnetic_field_xyz:
- 2.6355314024107495
- -35.48008866006315
- -31.716756403959277
sim_true_position_xy:
- 62.15727393602887
- -114.20313131753336
sim_true_heading: 1.861556772272082
sim_true_latitude: 34.69397053815646
sim_true_longitude: 137.42067837482273
sim_true_wheel_angular_velo:
- 8.130031887877397
- 8.263263014551882
sim_gnss_error_en:
- 0.028660013593037437
- 0.4866222667739001
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
