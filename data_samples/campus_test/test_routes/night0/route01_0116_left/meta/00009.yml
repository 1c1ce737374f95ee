ublox_latitude: 34.6947612
ublox_longitude: 137.4205364
wit_EKF_rpy:
- 0.12630969246201654
- 0.0756969259506341
- 119.09609354830414
whill_local_position_xyz:
- 36.641761753293956
- 0.031113160834352227
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.16699480432020783
whill_steering: 0.31
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.355555555555556
- 7.148148148148149
sim_time: 31.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0014662800106174526
- -0.0006367113117234156
- 0.20424089163835785
wit_linear_acceleration_xyz:
- -0.013008435780203149
- 0.22719067373985266
- 9.846188787085152
wit_magnetic_field_xyz:
- -3.1536782734336293
- -34.99552182965361
- -31.03401058012711
sim_true_position_xy:
- 48.725270942731086
- -27.325938026897877
sim_true_heading: 2.051197277292678
sim_true_latitude: 34.694753674971
sim_true_longitude: 137.42053178503977
sim_true_wheel_angular_velo:
- 6.386464398880646
- 7.04161283211199
sim_gnss_error_en:
- 0.4246847789295854
- 0.8371878401578068
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.31
- 0.81
sim_perturbation: ''
