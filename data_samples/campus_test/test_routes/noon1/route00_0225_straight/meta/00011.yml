ublox_latitude: 34.694524
ublox_longitude: 137.4205724
wit_EKF_rpy:
- 0.2695690505025982
- -0.027042904307554797
- 16.34480347856909
whill_local_position_xyz:
- 7.870261919891512
- 58.832722416728274
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.610324959052717
whill_steering: -0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.22962962962963
sim_time: 59.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001965238756023722
- -0.00029970087522049034
- -0.013636598240619625
wit_linear_acceleration_xyz:
- -0.017578131331698155
- 0.02779531333937711
- 9.839321986414582
wit_magnetic_field_xyz:
- 40.054346821949984
- -10.292627347923002
- -31.588915745871446
sim_true_position_xy:
- 50.995021553363486
- -53.18761217853229
sim_true_heading: 0.2936309904338774
sim_true_latitude: 34.69452055027836
sim_true_longitude: 137.42055655541776
sim_true_wheel_angular_velo:
- 8.308014045877341
- 8.260530140296797
sim_gnss_error_en:
- 1.449070405287795
- 0.38735301587288323
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 1.0
sim_perturbation: ''
