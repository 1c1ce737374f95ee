ublox_latitude: 34.6957974
ublox_longitude: 137.4186027
wit_EKF_rpy:
- 0.09832289917233256
- 0.346936058439656
- 114.94451523951648
whill_local_position_xyz:
- 2.4382694388516026
- 0.00515144052389073
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.004828248379403487
whill_steering: 0.02
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.118518518518519
- 7.125925925925926
sim_time: 3.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013012406096591135
- -0.0027173580044865357
- -0.0018314195444721344
wit_linear_acceleration_xyz:
- -0.025941990962086083
- 0.017251451420570375
- 9.789064354418173
wit_magnetic_field_xyz:
- -0.8056621486827646
- -36.12401189789259
- -32.8454362227334
sim_true_position_xy:
- -128.07018414673703
- 86.82767405560104
sim_true_heading: 1.9823693374619902
sim_true_latitude: 34.695782681558036
sim_true_longitude: 137.4186022314575
sim_true_wheel_angular_velo:
- 7.1133142033294545
- 7.116635916590413
sim_gnss_error_en:
- 0.04372444305730733
- 1.635439458339736
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
