ublox_latitude: 34.6947381
ublox_longitude: 137.4205174
wit_EKF_rpy:
- 0.2665221121196502
- -0.06559032742526741
- 146.38307035920786
whill_local_position_xyz:
- 37.65660350744127
- 0.5046963067109814
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.6364187585509752
whill_steering: 0.39
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.022222222222222
- 7.140740740740741
sim_time: 34.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.005332719141635427
- -0.003453455201614424
- 0.37060515814418604
wit_linear_acceleration_xyz:
- 6.665006317922023e-05
- 0.4101803728317997
- 9.76411242501991
wit_magnetic_field_xyz:
- -15.608594499640432
- -26.4413506927595
- -32.151606047907215
sim_true_position_xy:
- 47.60690041979245
- -28.314315786662114
sim_true_heading: 2.527260478697144
sim_true_latitude: 34.694744765501916
sim_true_longitude: 137.42051957914714
sim_true_wheel_angular_velo:
- 6.026288403098959
- 7.209099762173004
sim_gnss_error_en:
- -0.19515415013597118
- -0.7343513928914588
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.39
- 0.8
sim_perturbation: ''
