ublox_latitude: 34.6942829
ublox_longitude: 137.4206762
wit_EKF_rpy:
- 0.1896473072350808
- -0.12074332945198728
- -163.57674162301848
whill_local_position_xyz:
- 39.82794001689885
- 53.29560207544444
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5487033364457123
whill_steering: 0.04
whill_throttle: 0.64
whill_LR_wheel_angular_velo:
- 7.992592592592593
- 7.903703703703704
sim_time: 76.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0010452588142301992
- 0.0032410701622850513
- 0.023633418449720327
wit_linear_acceleration_xyz:
- -0.19042347108093252
- 0.060545740655785454
- 9.816742833366057
wit_magnetic_field_xyz:
- -22.502671348338676
- -3.0471886282916882
- -30.806707030381137
sim_true_position_xy:
- 61.87788947250242
- -78.68563681737605
sim_true_heading: -2.851311499651672
sim_true_latitude: 34.69429070312876
sim_true_longitude: 137.4206753282648
sim_true_wheel_angular_velo:
- 7.858556946688595
- 7.9367638853320335
sim_gnss_error_en:
- 0.08071423658874888
- -0.8703706046770022
sim_target_speed: 0.7011464206119948
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.64
sim_perturbation: ''
