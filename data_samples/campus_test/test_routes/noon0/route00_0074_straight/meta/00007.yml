ublox_latitude: 34.6941096
ublox_longitude: 137.4207201
wit_EKF_rpy:
- 0.2503997147863911
- 0.10576325837209997
- 19.510196712634823
whill_local_position_xyz:
- 10.165550498466095
- 11.175025247676668
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.666031173851518
whill_steering: -0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.185185185185185
sim_time: 20.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0025376422662361014
- -0.0003253730935306786
- 0.010828180597631272
wit_linear_acceleration_xyz:
- -0.0070230022034200625
- 0.05591473808906097
- 9.823799604582133
wit_magnetic_field_xyz:
- 40.90177656575827
- -11.556807967802053
- -31.684485327611494
sim_true_position_xy:
- 65.00820339820434
- -99.00999498858597
sim_true_heading: 0.3258884236482418
sim_true_latitude: 34.69410749330107
sim_true_longitude: 137.42070949059234
sim_true_wheel_angular_velo:
- 8.187051715461449
- 8.207528166070963
sim_gnss_error_en:
- 0.9718535901094434
- 0.2372002888977411
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.98
sim_perturbation: ''
