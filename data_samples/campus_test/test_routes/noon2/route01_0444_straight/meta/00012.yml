ublox_latitude: 34.6939616
ublox_longitude: 137.4206488
wit_EKF_rpy:
- 0.10466983934167784
- -0.01083833606963054
- 102.12904050843547
whill_local_position_xyz:
- 53.27614415962269
- 86.91804831948342
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.09568755381861996
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.200000000000001
sim_time: 114.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009145370324746861
- -0.0025955100158463248
- -0.009082875333737589
wit_linear_acceleration_xyz:
- 0.024070903511559213
- 0.00659028179233607
- 9.772852295091504
wit_magnetic_field_xyz:
- 6.602311851894255
- -36.04300334998196
- -32.37071130432743
sim_true_position_xy:
- 58.936104284309444
- -115.03767741801707
sim_true_heading: 1.7761673065569594
sim_true_latitude: 34.69396301550725
sim_true_longitude: 137.42064321941984
sim_true_wheel_angular_velo:
- 8.253745461521007
- 8.2290537386762
sim_gnss_error_en:
- 0.5135952772904979
- -0.1603186245240594
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
