ublox_latitude: 34.6957749
ublox_longitude: 137.4185906
wit_EKF_rpy:
- 0.014864158570129297
- 0.21914694480753888
- 114.08073719730326
whill_local_position_xyz:
- 3.2007193568710246
- 0.024958328512521007
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.010661449532850269
whill_steering: 0.14
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.051851851851852
- 7.118518518518519
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013201797094263472
- -0.002831265299715581
- 0.03970963314940536
wit_linear_acceleration_xyz:
- -0.015293523605606941
- 0.043355255500935046
- 9.808411195746508
wit_magnetic_field_xyz:
- -0.35824925814631453
- -35.4342607642461
- -32.52755570944823
sim_true_position_xy:
- -128.76427430875796
- 86.50645377723876
sim_true_heading: 1.988715747786637
sim_true_latitude: 34.69577978589932
sim_true_longitude: 137.41859465614925
sim_true_wheel_angular_velo:
- 7.026272945103554
- 7.155747136633057
sim_gnss_error_en:
- -0.36875553232717695
- -0.5472844788514415
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
