ublox_latitude: 34.695776
ublox_longitude: 137.4186236
wit_EKF_rpy:
- 0.28184555084978086
- 0.12452760770155243
- 114.64548190804089
whill_local_position_xyz:
- 1.3853237534318148
- 0.0020755813807774586
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.008996023083117729
whill_steering: 0.01
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.8
- 6.851851851851852
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013905991943647638
- -0.0009584627067589618
- 0.013917677174434063
wit_linear_acceleration_xyz:
- 0.06750110534531209
- 0.06171740264219121
- 9.84049237696057
wit_magnetic_field_xyz:
- -0.4318988509497025
- -34.93616499584078
- -32.078496963497074
sim_true_position_xy:
- -127.11117614479367
- 87.24332166506176
sim_true_heading: 1.987527694000157
sim_true_latitude: 34.69578642844423
sim_true_longitude: 137.41861269808737
sim_true_wheel_angular_velo:
- 6.832091408117266
- 6.87456855317465
sim_gnss_error_en:
- 0.9950967985897058
- -1.1619657544028745
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
