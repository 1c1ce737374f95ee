ublox_latitude: 34.6946636
ublox_longitude: 137.4205468
wit_EKF_rpy:
- 0.1915639828230853
- 0.3485006173815404
- -159.55950057091405
whill_local_position_xyz:
- 39.255959786928386
- 10.87347241302818
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.602316322807233
whill_steering: -0.09
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.22962962962963
- 8.200000000000001
sim_time: 42.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002762070963639407
- -0.0016879208932294965
- -0.0397268911900738
wit_linear_acceleration_xyz:
- -0.026428109513369078
- -0.018560425673634622
- 9.824995760979803
wit_magnetic_field_xyz:
- -22.950206451820264
- -1.4519439089560928
- -30.70639932721601
sim_true_position_xy:
- 49.57700187540239
- -38.37806791128236
sim_true_heading: -2.7962303930471055
sim_true_latitude: 34.694654047848076
sim_true_longitude: 137.42054108013792
sim_true_wheel_angular_velo:
- 8.238294682002488
- 8.10273571875487
sim_gnss_error_en:
- 0.5282704072115257
- 1.0633311917707597
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.09
- 0.99
sim_perturbation: ''
