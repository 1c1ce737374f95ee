ublox_latitude: 34.6957706
ublox_longitude: 137.418601
wit_EKF_rpy:
- 0.20425659411402403
- 0.29277146109644353
- 118.37798558470301
whill_local_position_xyz:
- 3.7719783780499174
- 0.05920617349116821
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07537795131120542
whill_steering: 0.26
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.948148148148149
- 7.333333333333334
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00035191620905687356
- -0.0003879656028447228
- 0.12466976257927534
wit_linear_acceleration_xyz:
- -0.016849423179168772
- 0.16690010439256595
- 9.820686915856255
wit_magnetic_field_xyz:
- -2.862046323713288
- -34.72083726127567
- -32.09229621420248
sim_true_position_xy:
- -129.28507789070136
- 86.2407860265099
sim_true_heading: 2.054912775850985
sim_true_latitude: 34.69577739102844
sim_true_longitude: 137.41858897209687
sim_true_wheel_angular_velo:
- 6.958765693815256
- 7.36185573566822
sim_gnss_error_en:
- 1.1040703792585194
- -0.7533433037414482
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
