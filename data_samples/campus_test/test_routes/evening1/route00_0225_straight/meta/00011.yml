ublox_latitude: 34.6944885
ublox_longitude: 137.4205641
wit_EKF_rpy:
- -0.008546051105978829
- 0.12864760630449354
- 20.877550721860324
whill_local_position_xyz:
- 7.310218173007507
- 56.25516467620654
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6653368200984722
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.162962962962963
- 8.192592592592593
sim_time: 59.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002494819473863516
- 0.001501555453272459
- 0.017742485678352432
wit_linear_acceleration_xyz:
- 0.00023091564127191745
- 0.01812887830602715
- 9.794250805026197
wit_magnetic_field_xyz:
- 41.09463097076879
- -12.15568611983553
- -32.4634211153441
sim_true_position_xy:
- 51.73411224432478
- -55.66329983735933
sim_true_heading: 0.3283377373994414
sim_true_latitude: 34.694498233678935
sim_true_longitude: 137.42056462164044
sim_true_wheel_angular_velo:
- 8.179048609180809
- 8.226462053117213
sim_gnss_error_en:
- -0.04969971326909839
- -1.0770202603988235
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
