ublox_latitude: 34.6957728
ublox_longitude: 137.4186002
wit_EKF_rpy:
- -0.00706402942483127
- 0.2668187549728096
- 114.0408652906728
whill_local_position_xyz:
- 2.1452937800362344
- 0.019010352379544977
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.009275865236082207
whill_steering: -0.02
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 7.037037037037037
- 6.9185185185185185
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003075302945531987
- -0.0021656278261826525
- -0.009844151053028449
wit_linear_acceleration_xyz:
- 0.009935167996351052
- -0.012696115603913758
- 9.796300684439519
wit_magnetic_field_xyz:
- -0.15935015612000739
- -35.05271336514375
- -32.96208926960293
sim_true_position_xy:
- -127.7978735602927
- 86.92979615814482
sim_true_heading: 1.9872562908533853
sim_true_latitude: 34.69578360214996
sim_true_longitude: 137.41860520346222
sim_true_wheel_angular_velo:
- 6.991669679660174
- 6.9555943081670195
sim_gnss_error_en:
- -0.45956918416422143
- -1.197044840222816
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
