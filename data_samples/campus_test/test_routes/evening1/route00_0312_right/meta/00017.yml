ublox_latitude: 34.6947335
ublox_longitude: 137.4204865
wit_EKF_rpy:
- -0.12943187295368838
- 0.055019915008319265
- -19.19474082557489
whill_local_position_xyz:
- 6.506683266059443
- 84.71548194403654
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.9756729441542709
whill_steering: -0.2
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.54814814814815
- 7.7481481481481485
sim_time: 82.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004448251889178478
- 0.0024198166546015973
- -0.2427204875300799
wit_linear_acceleration_xyz:
- 0.0016912022749790935
- -0.3215136944178199
- 9.809529451180278
wit_magnetic_field_xyz:
- 37.987838312933825
- 8.140310232091222
- -32.23246036259479
sim_true_position_xy:
- 44.37313252476128
- -28.0716893169493
sim_true_heading: -0.36372309307743533
sim_true_latitude: 34.69474695275214
sim_true_longitude: 137.42048428599122
sim_true_wheel_angular_velo:
- 8.560720522038661
- 7.7791250618517145
sim_gnss_error_en:
- 0.20392291082562403
- -1.4911239241974097
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.2
- 0.98
sim_perturbation: ''
