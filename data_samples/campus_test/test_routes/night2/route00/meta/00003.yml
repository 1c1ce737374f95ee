ublox_latitude: 34.6957814
ublox_longitude: 137.4186186
wit_EKF_rpy:
- 0.22530128589733656
- 0.27027078700624524
- 113.74741603426044
whill_local_position_xyz:
- 0.14211079825420436
- 0.00026612111424497277
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.003351095706211691
whill_steering: 0.0
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.7037037037037037
- 2.696296296296296
sim_time: 0.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0016530309120594024
- -0.0028085194568420097
- 0.0080038647625885
wit_linear_acceleration_xyz:
- 0.5538601382331828
- 0.04144424443552526
- 9.781224709910333
wit_magnetic_field_xyz:
- 0.08614147870283698
- -35.096306273328274
- -32.37196069541452
sim_true_position_xy:
- -125.9804804492521
- 87.73353912040427
sim_true_heading: 1.9812111874795795
sim_true_latitude: 34.69579084754462
sim_true_longitude: 137.41862503852076
sim_true_wheel_angular_velo:
- 2.688011350803576
- 2.7108431973040488
sim_gnss_error_en:
- -0.5870426609890181
- -1.0493270024665933
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
