ublox_latitude: 34.6947136
ublox_longitude: 137.4204883
wit_EKF_rpy:
- 0.019791088215567076
- -0.2277745527797442
- 10.035282722299828
whill_local_position_xyz:
- 5.709349256445182
- 82.42847699893376
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4844460823624757
whill_steering: -0.29
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.555555555555555
- 7.896296296296296
sim_time: 80.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0035502474351453506
- 0.0016904302573420796
- -0.1959118683035532
wit_linear_acceleration_xyz:
- -0.016539263679001083
- -0.24101277556760226
- 9.81434018736151
wit_magnetic_field_xyz:
- 40.97044242160156
- -6.914709052976709
- -32.883458586889766
sim_true_position_xy:
- 44.12077249313709
- -30.488520068459408
sim_true_heading: 0.14524884939352445
sim_true_latitude: 34.69472516675467
sim_true_longitude: 137.4204815316212
sim_true_wheel_angular_velo:
- 8.579330725766413
- 7.936551572401014
sim_gnss_error_en:
- 0.6197507117017413
- -1.286490732681516
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.29
- 0.98
sim_perturbation: ''
