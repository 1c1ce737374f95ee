ublox_latitude: 34.6957764
ublox_longitude: 137.418608
wit_EKF_rpy:
- -0.010130491211667569
- 0.12320463890904204
- 114.07838507997943
whill_local_position_xyz:
- 2.4051830383363537
- 0.006585876762240431
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.00388117985315415
whill_steering: 0.05
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.02962962962963
- 7.0814814814814815
sim_time: 3.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002558895460748948
- 0.0005402845776353272
- 0.015750307979228485
wit_linear_acceleration_xyz:
- 0.04556092772096109
- 0.013345282638317609
- 9.815116484654231
wit_magnetic_field_xyz:
- -0.7777977152807568
- -36.55825861019326
- -32.46239667773988
sim_true_position_xy:
- -128.04725630574393
- 86.83447835547133
sim_true_heading: 1.9822267350085845
sim_true_latitude: 34.69578274289682
sim_true_longitude: 137.4186024816928
sim_true_wheel_angular_velo:
- 7.044225205487173
- 7.088307465166285
sim_gnss_error_en:
- 0.5032450476172808
- -0.7086736382358508
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
