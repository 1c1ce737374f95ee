ublox_latitude: 34.6939604
ublox_longitude: 137.42065
wit_EKF_rpy:
- 0.03151983195516986
- 0.2100224929813206
- 102.32649530748866
whill_local_position_xyz:
- 52.968077200477346
- 86.94721244629508
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0927200625000836
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.214814814814815
sim_time: 113.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00020613680297862158
- -0.003964284232766322
- -0.019051791736281985
wit_linear_acceleration_xyz:
- -0.01368378978891649
- -0.018234539624584108
- 9.795395687050288
wit_magnetic_field_xyz:
- 6.507511349137346
- -36.00762740020784
- -32.42093610121819
sim_true_position_xy:
- 59.23850348708377
- -114.97427283028229
sim_true_heading: 1.7791617634169983
sim_true_latitude: 34.69396358703707
sim_true_longitude: 137.42064651976187
sim_true_wheel_angular_velo:
- 8.263951827324417
- 8.209956334559406
sim_gnss_error_en:
- 0.3184486635216053
- -0.35648604743172235
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
