ublox_latitude: 34.6957809
ublox_longitude: 137.4185876
wit_EKF_rpy:
- -0.10687341371056949
- -0.5849926483100822
- 115.56519642362518
whill_local_position_xyz:
- 3.506434856482552
- -0.024528646231507665
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.030544681936358405
whill_steering: 0.22
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.022222222222222
- 7.392592592592593
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005698524174505868
- 0.0019445115573103308
- 0.10276460105326299
wit_linear_acceleration_xyz:
- 0.022665867525654457
- 0.09423575925201544
- 9.837366301867812
wit_magnetic_field_xyz:
- -1.145012803769268
- -34.924964658171156
- -32.89176844254681
sim_true_position_xy:
- -129.0595359010405
- 86.4293184869205
sim_true_heading: 2.0097185094292804
sim_true_latitude: 34.69577909054252
sim_true_longitude: 137.41859143365173
sim_true_wheel_angular_velo:
- 7.04147462479561
- 7.378934087564377
sim_gnss_error_en:
- -0.35052967352835246
- 0.19537931350688809
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
