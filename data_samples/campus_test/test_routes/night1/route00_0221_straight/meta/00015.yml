ublox_latitude: 34.6945119
ublox_longitude: 137.4205553
wit_EKF_rpy:
- -0.11964822245704054
- 0.007176659265552866
- 16.35531900825264
whill_local_position_xyz:
- 7.38585521260419
- 59.351697541805414
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6308852535428187
whill_steering: -0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.296296296296296
sim_time: 59.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014001793544241284
- 0.0022464295014616442
- -0.024831742154749863
wit_linear_acceleration_xyz:
- 0.009879737195587438
- -0.05056768880072959
- 9.830810067640993
wit_magnetic_field_xyz:
- 41.490662613262245
- -10.39931773981773
- -33.283930641267816
sim_true_position_xy:
- 50.85957889201083
- -52.95315706886947
sim_true_heading: 0.30135430230007065
sim_true_latitude: 34.69452266373105
sim_true_longitude: 137.42055507722193
sim_true_wheel_angular_velo:
- 8.320362255903383
- 8.245020687036487
sim_gnss_error_en:
- 0.020856022104085048
- -1.1956180397073168
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.98
sim_perturbation: ''
