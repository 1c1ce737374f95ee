ublox_latitude: 34.6946445
ublox_longitude: 137.4205424
wit_EKF_rpy:
- 0.16280306866868957
- 0.2564063851218793
- -159.54920685206682
whill_local_position_xyz:
- 38.96530606758137
- 10.776696326362284
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5798699720522809
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.355555555555556
- 8.207407407407407
sim_time: 44.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004328838372776036
- -0.002800909515106327
- -0.03024124039532408
wit_linear_acceleration_xyz:
- -0.032566573147675366
- -0.011299253477774284
- 9.759975974015084
wit_magnetic_field_xyz:
- -23.218054748094637
- -1.1934501277428968
- -32.118415036955206
sim_true_position_xy:
- 49.61101821468216
- -38.509371934754746
sim_true_heading: -2.8101633414242815
sim_true_latitude: 34.69465286423413
sim_true_longitude: 137.4205414513823
sim_true_wheel_angular_velo:
- 8.365034166044332
- 8.26378426080816
sim_gnss_error_en:
- 0.08857673137665087
- -0.9275511763737877
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
