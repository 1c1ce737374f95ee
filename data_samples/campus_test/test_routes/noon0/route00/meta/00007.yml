ublox_latitude: 34.6957792
ublox_longitude: 137.4186274
wit_EKF_rpy:
- 0.18971099633073793
- -0.20947091426748443
- 114.03573966562354
whill_local_position_xyz:
- 0.8867468553432475
- 0.0021231500958252864
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.004509528879653306
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.22962962962963
- 6.266666666666667
sim_time: 1.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019128233875532435
- -0.0004988318149996431
- 0.007393524591001957
wit_linear_acceleration_xyz:
- 0.24699790625995863
- 0.038263798811290294
- 9.815880536447898
wit_magnetic_field_xyz:
- -0.424010689915807
- -36.12041669462678
- -31.53569638548451
sim_true_position_xy:
- -126.65239208547415
- 87.44179855503994
sim_true_heading: 1.9823044651728186
sim_true_latitude: 34.69578821762865
sim_true_longitude: 137.41861770526486
sim_true_wheel_angular_velo:
- 6.253257902650388
- 6.270258934786922
sim_gnss_error_en:
- 0.8868051060849712
- -1.0003686591116914
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
