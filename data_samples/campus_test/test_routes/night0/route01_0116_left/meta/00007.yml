ublox_latitude: 34.6947631
ublox_longitude: 137.4205385
wit_EKF_rpy:
- 0.10353318444938331
- -0.027931159698779812
- 114.1688525641612
whill_local_position_xyz:
- 36.13973748107904
- -0.030032698633066412
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08114353035283202
whill_steering: 0.24
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.488888888888889
- 7.007407407407408
sim_time: 30.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002188621118511283
- -0.0014834994453621208
- 0.13354314640463394
wit_linear_acceleration_xyz:
- -0.01742700227012771
- 0.15158189875921793
- 9.836519419055133
wit_magnetic_field_xyz:
- -0.2688981472230855
- -35.86966935618453
- -31.211256646172117
sim_true_position_xy:
- 49.1811825676423
- -27.114307777393712
sim_true_heading: 1.9653389199216669
sim_true_latitude: 34.69475558264519
sim_true_longitude: 137.42053676084754
sim_true_wheel_angular_velo:
- 6.4937986180145515
- 6.92685829055795
sim_gnss_error_en:
- 0.15767163621359453
- 0.8333423701173537
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.24
- 0.8
sim_perturbation: ''
