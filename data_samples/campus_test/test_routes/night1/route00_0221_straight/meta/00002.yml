ublox_latitude: 34.6944713
ublox_longitude: 137.4205675
wit_EKF_rpy:
- -0.06288186816396243
- 0.12693027032816748
- 15.921119428428526
whill_local_position_xyz:
- 7.685955390355984
- 55.32812465402457
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6238745830864227
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.318518518518518
sim_time: 55.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002860162326833281
- 0.0011266815922888194
- 0.02544794592821646
wit_linear_acceleration_xyz:
- -0.010718387637460143
- 0.021503386053189372
- 9.853720035220297
wit_magnetic_field_xyz:
- 41.8555270659828
- -10.371324445262095
- -32.90030206502216
sim_true_position_xy:
- 52.10963547860429
- -56.784204636404645
sim_true_heading: 0.29396486708150293
sim_true_latitude: 34.694488129500826
sim_true_longitude: 137.42056871999955
sim_true_wheel_angular_velo:
- 8.192061950788633
- 8.276130703087437
sim_gnss_error_en:
- -0.11543892379784115
- -1.863213206384124
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
