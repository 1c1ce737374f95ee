ublox_latitude: 34.6944874
ublox_longitude: 137.4205689
wit_EKF_rpy:
- -0.020682252922359937
- -0.3697690977618718
- 19.939616350173537
whill_local_position_xyz:
- 7.389773470520612
- 55.3405458630088
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6486454120096565
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.192592592592593
sim_time: 58.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003703977474476102
- 0.002251595217669363
- 0.02828947067455674
wit_linear_acceleration_xyz:
- 0.007687911847527344
- 0.028959696378263844
- 9.799448472449509
wit_magnetic_field_xyz:
- 40.927416960120524
- -11.918081421108345
- -32.40227168514621
sim_true_position_xy:
- 52.02442661461068
- -56.53738120210272
sim_true_heading: 0.3118102475533977
sim_true_latitude: 34.69449035444277
sim_true_longitude: 137.4205677900526
sim_true_wheel_angular_velo:
- 8.15240119881508
- 8.234627921930391
sim_gnss_error_en:
- 0.10247405108226872
- -0.32713450736489036
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
