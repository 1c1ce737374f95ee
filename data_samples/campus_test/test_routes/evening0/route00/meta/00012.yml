ublox_latitude: 34.695769
ublox_longitude: 137.4186122
wit_EKF_rpy:
- -0.09792228393988839
- -0.15834018912797673
- 113.53055538807621
whill_local_position_xyz:
- 2.1639774898406996
- 0.03282375518798644
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.018279918823444923
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.985185185185186
- 7.007407407407408
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019099483267803693
- -0.0014042132309250743
- 0.0061454234911613595
wit_linear_acceleration_xyz:
- 0.01596997240506834
- -0.01225733033135766
- 9.799316159179199
wit_magnetic_field_xyz:
- -0.18226438463394656
- -37.13752253596395
- -32.173634718298494
sim_true_position_xy:
- -127.8103002496037
- 86.90988024019188
sim_true_heading: 1.9959835444563696
sim_true_latitude: 34.69578342262063
sim_true_longitude: 137.41860506783934
sim_true_wheel_angular_velo:
- 6.995044981662665
- 7.00575759095357
sim_gnss_error_en:
- 0.651275585042028
- -1.5985545740788925
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
