ublox_latitude: 34.6957897
ublox_longitude: 137.418583
wit_EKF_rpy:
- 0.07591707664585388
- 0.3641115303676061
- 132.50277898643233
whill_local_position_xyz:
- 5.068295175843467
- 0.30056932773152223
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.33535611826370565
whill_steering: 0.4
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.592592592592593
- 7.703703703703704
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013962435259559755
- -0.0009176996530072002
- 0.3005608032821986
wit_linear_acceleration_xyz:
- -0.006781628150311858
- 0.33858015393250607
- 9.809099737307594
wit_magnetic_field_xyz:
- -9.94853085927084
- -31.677523407932622
- -31.468559463878687
sim_true_position_xy:
- -130.39046257153777
- 85.5032713583045
sim_true_heading: 2.3134805869815853
sim_true_latitude: 34.6957707427197
sim_true_longitude: 137.41857690795194
sim_true_wheel_angular_velo:
- 6.678678917549882
- 7.662740633372992
sim_gnss_error_en:
- 0.5539124755804424
- 2.09811386272034
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
