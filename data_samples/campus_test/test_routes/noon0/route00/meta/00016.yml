ublox_latitude: 34.6957671
ublox_longitude: 137.4186016
wit_EKF_rpy:
- 0.07789524066202155
- 0.16740083762095492
- 115.72312728096033
whill_local_position_xyz:
- 3.2415025525421877
- 0.03454171840233208
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.032179735257052214
whill_steering: 0.15
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 7.0814814814814815
- 7.274074074074075
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0027710869022179994
- -0.0012509115208726618
- 0.04966653453264174
wit_linear_acceleration_xyz:
- -0.0064627841081598535
- 0.0654147047580283
- 9.817893541965606
wit_magnetic_field_xyz:
- -1.346264752154149
- -36.00669167378158
- -31.501194203585634
sim_true_position_xy:
- -128.80208837915356
- 86.48027845070997
sim_true_heading: 2.00982910477883
sim_true_latitude: 34.69577954994267
sim_true_longitude: 137.4185942434474
sim_true_wheel_angular_velo:
- 7.096860805279503
- 7.26039709285064
sim_gnss_error_en:
- 0.6741524916284929
- -1.3784964382246496
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
