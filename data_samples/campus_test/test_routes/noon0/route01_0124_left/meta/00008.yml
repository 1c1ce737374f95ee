ublox_latitude: 34.6947457
ublox_longitude: 137.4205323
wit_EKF_rpy:
- 0.1494675375463092
- 0.08956285724889848
- 115.97462401030074
whill_local_position_xyz:
- 36.04856347778915
- -0.07498079705956963
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10761758096685137
whill_steering: 0.31
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.333333333333334
- 6.911111111111111
sim_time: 33.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004582562591907812
- -0.0018462580845460632
- 0.19153428164020445
wit_linear_acceleration_xyz:
- 0.006961101120838035
- 0.21457220481831066
- 9.76291030833233
wit_magnetic_field_xyz:
- -1.0910778845664715
- -34.94027593983525
- -32.38563422492126
sim_true_position_xy:
- 48.956625846652635
- -27.25394370666899
sim_true_heading: 1.998099168759734
sim_true_latitude: 34.69475432393749
sim_true_longitude: 137.42053431003922
sim_true_wheel_angular_velo:
- 6.34130417643106
- 6.959642521837992
sim_gnss_error_en:
- -0.18375413014784112
- -0.9581107937927302
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.31
- 0.8
sim_perturbation: ''
