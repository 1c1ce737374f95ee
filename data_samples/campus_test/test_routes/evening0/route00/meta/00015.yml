ublox_latitude: 34.6957666
ublox_longitude: 137.4185983
wit_EKF_rpy:
- -0.07840133368663249
- 0.187905218782429
- 114.0667274175978
whill_local_position_xyz:
- 2.9586231818260345
- 0.049933420821518075
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.028357721742043946
whill_steering: 0.1
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.0888888888888895
- 7.192592592592593
sim_time: 3.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013532922149468991
- -0.0012287973196537336
- 0.030919951220319448
wit_linear_acceleration_xyz:
- 0.03450678830607469
- 0.017433767871977285
- 9.806097885057712
wit_magnetic_field_xyz:
- -0.5991170858010713
- -36.435250201922244
- -32.01982609664799
sim_true_position_xy:
- -128.53265025823274
- 86.57996337063604
sim_true_heading: 2.005913921398516
sim_true_latitude: 34.69578044856498
sim_true_longitude: 137.41859718410194
sim_true_wheel_angular_velo:
- 7.089544368021823
- 7.180628300287938
sim_gnss_error_en:
- 0.1036823785132572
- -1.5366515695847864
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
