ublox_latitude: 34.6957929
ublox_longitude: 137.4185934
wit_EKF_rpy:
- 0.12215455355775368
- 0.0008327551853741655
- 119.24216979161372
whill_local_position_xyz:
- 4.021262142539037
- 0.08066324119967433
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.105521089381705
whill_steering: 0.26
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.859259259259259
- 7.45925925925926
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007576094143062873
- -0.0008381572357082772
- 0.14116479481604258
wit_linear_acceleration_xyz:
- -0.011254138180093473
- 0.1754649543251608
- 9.840621743118263
wit_magnetic_field_xyz:
- -3.9098939762448754
- -35.181270616217475
- -31.70308928506212
sim_true_position_xy:
- -129.51264962252736
- 86.1223778534954
sim_true_heading: 2.083684711046838
sim_true_latitude: 34.695776323634476
sim_true_longitude: 137.41858648837854
sim_true_wheel_angular_velo:
- 6.949919672215996
- 7.426226059691091
sim_gnss_error_en:
- 0.6360108793577207
- 1.8365130948850628
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
