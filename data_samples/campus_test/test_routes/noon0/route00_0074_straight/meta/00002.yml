ublox_latitude: 34.6940943
ublox_longitude: 137.4207201
wit_EKF_rpy:
- -0.022325962692758133
- 0.25444617297702105
- 17.625525405730777
whill_local_position_xyz:
- 10.292714554161043
- 9.648237020530132
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6350030840830243
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.074074074074074
- 8.222222222222223
sim_time: 19.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0025545140620200192
- 0.0009711059434088129
- 0.04370199814710975
wit_linear_acceleration_xyz:
- 0.0008081648047338374
- 0.049240681344836036
- 9.825881843475441
wit_magnetic_field_xyz:
- 41.181980348042345
- -11.023731019830123
- -31.37580364273359
sim_true_position_xy:
- 65.48215384144612
- -100.46932465483619
sim_true_heading: 0.2952209976155067
sim_true_latitude: 34.69409433845162
sim_true_longitude: 137.4207146631092
sim_true_wheel_angular_velo:
- 8.097797277687926
- 8.22850000047203
sim_gnss_error_en:
- 0.49725859995753674
- -0.004196859484695753
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
