ublox_latitude: 34.6947249
ublox_longitude: 137.4204791
wit_EKF_rpy:
- -0.07164308526377984
- 0.08466440764518152
- 0.08318834250396481
whill_local_position_xyz:
- 6.365861973280266
- 83.48285076059165
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.3412309911711255
whill_steering: -0.28
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.651851851851852
- 7.940740740740741
sim_time: 78.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011107978223342618
- 0.0011306849504820245
- -0.24225819066431323
wit_linear_acceleration_xyz:
- -0.01454617285454183
- -0.3127045301081974
- 9.843960144090847
wit_magnetic_field_xyz:
- 41.52260675315864
- -1.572332346043571
- -32.123661573704055
sim_true_position_xy:
- 44.07032526312246
- -29.80935199477842
sim_true_heading: 0.015329153629848324
sim_true_latitude: 34.69473128897345
sim_true_longitude: 137.42048098107836
sim_true_wheel_angular_velo:
- 8.665203616162806
- 7.8886628402037635
sim_gnss_error_en:
- -0.17101270098030175
- -0.7092184085391866
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.28
- 0.98
sim_perturbation: ''
