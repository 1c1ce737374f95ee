ublox_latitude: 34.6941278
ublox_longitude: 137.420701
wit_EKF_rpy:
- -0.15727070655507333
- -0.014016665120902718
- 16.569717237214075
whill_local_position_xyz:
- 10.02677062479679
- 13.57748460025212
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6102175861306354
whill_steering: 0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.303703703703704
- 8.318518518518518
sim_time: 22.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.000758577548840183
- 0.0015280423416258308
- -0.023472879212520063
wit_linear_acceleration_xyz:
- -0.019811550049009925
- -0.055084949859679044
- 9.854042815171217
wit_magnetic_field_xyz:
- 41.18770783194486
- -9.985368496973066
- -30.727920777844343
sim_true_position_xy:
- 64.28595674183808
- -96.75563357252729
sim_true_heading: 0.2711657806160783
sim_true_latitude: 34.69412781481178
sim_true_longitude: 137.42070160826313
sim_true_wheel_angular_velo:
- 8.34126858318741
- 8.266932463301782
sim_gnss_error_en:
- -0.05980675192033408
- -0.006560872202768769
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 1.0
sim_perturbation: ''
