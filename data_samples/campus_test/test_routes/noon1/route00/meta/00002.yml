ublox_latitude: 34.6957816
ublox_longitude: 137.4186367
wit_EKF_rpy:
- 0.1751433277445351
- 0.3073288086973289
- 114.02508272281227
whill_local_position_xyz:
- 0.05686110856749786
- -1.346755885617434e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0005933825656812805
whill_steering: 0.0
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.525925925925926
- 1.488888888888889
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0017949977416883843
- 0.0004217846931962632
- -0.001362095024360378
wit_linear_acceleration_xyz:
- 0.469491733775351
- 0.029510342263369013
- 9.830485342378012
wit_magnetic_field_xyz:
- -0.05224431960215967
- -35.90274829918099
- -32.230159675950475
sim_true_position_xy:
- -125.90668445057705
- 87.76564068708124
sim_true_heading: 1.9775367149172158
sim_true_latitude: 34.69579113692643
sim_true_longitude: 137.4186258439317
sim_true_wheel_angular_velo:
- 1.5157207520709222
- 1.5048164522373362
sim_gnss_error_en:
- 0.9973876933503444
- -1.0550100947040826
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
