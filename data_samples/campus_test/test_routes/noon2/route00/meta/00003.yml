ublox_latitude: 34.6958101
ublox_longitude: 137.4186255
wit_EKF_rpy:
- 0.11775805431556488
- 0.2547740597247195
- 114.56752638816099
whill_local_position_xyz:
- 0.14197210680995226
- 0.00017445153003059298
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0013412346286264618
whill_steering: 0.0
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.7111111111111112
- 2.696296296296296
sim_time: 0.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0002458306412285276
- -0.004107017603513597
- -0.003903057841726094
wit_linear_acceleration_xyz:
- 0.567615926198475
- 0.0185024565250971
- 9.781485755704807
wit_magnetic_field_xyz:
- -1.0692203042195567
- -35.592384723508665
- -32.58572454411347
sim_true_position_xy:
- -125.98052240795987
- 87.73363590386083
sim_true_heading: 1.9791481544473353
sim_true_latitude: 34.695790848417055
sim_true_longitude: 137.41862503806283
sim_true_wheel_angular_velo:
- 2.702509929384255
- 2.6963446187233697
sim_gnss_error_en:
- 0.043370128450401
- 2.1376944922865877
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
