ublox_latitude: 34.6944868
ublox_longitude: 137.4205616
wit_EKF_rpy:
- 0.022179168895727165
- 0.10538995318781248
- 17.526570297100452
whill_local_position_xyz:
- 7.579981352003937
- 56.8663956420449
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6523196557055677
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.296296296296296
sim_time: 57.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007864334087146174
- 0.002437871859454985
- 0.012184280921912077
wit_linear_acceleration_xyz:
- -0.007023922692913692
- 0.019667555290947575
- 9.859190721374853
wit_magnetic_field_xyz:
- 41.49467126517424
- -10.810092611461371
- -32.482052718480375
sim_true_position_xy:
- 51.64023085860476
- -55.31692901617267
sim_true_heading: 0.3223100239259793
sim_true_latitude: 34.694501355970125
sim_true_longitude: 137.42056359704827
sim_true_wheel_angular_velo:
- 8.214739944205867
- 8.254301193334127
sim_gnss_error_en:
- -0.18172017676079633
- -1.616015820597682
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
