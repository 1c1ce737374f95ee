ublox_latitude: 34.6957841
ublox_longitude: 137.4186307
wit_EKF_rpy:
- -0.0029397712877271003
- -0.08927443686929737
- 113.98191967101808
whill_local_position_xyz:
- 0.6586930405521753
- 0.0012352467870078282
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.003352242785727119
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 5.770370370370371
- 5.807407407407408
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014487629299601568
- -0.00025730305622646935
- 0.006418147103968706
wit_linear_acceleration_xyz:
- 0.34861272827432005
- 0.003767448515218083
- 9.806212894956154
wit_magnetic_field_xyz:
- -1.0464448915095108
- -36.344835546579965
- -32.10185105396997
sim_true_position_xy:
- -126.44460902839002
- 87.53234020213323
sim_true_heading: 1.981258137379898
sim_true_latitude: 34.69578903382269
sim_true_longitude: 137.41861997301282
sim_true_wheel_angular_velo:
- 5.789390187479667
- 5.798638301178445
sim_gnss_error_en:
- 0.9843898409291223
- -0.5519331490697619
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
