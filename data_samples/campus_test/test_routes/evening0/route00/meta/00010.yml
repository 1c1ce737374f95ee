ublox_latitude: 34.6957708
ublox_longitude: 137.4186172
wit_EKF_rpy:
- -0.042404736611651644
- -0.05300874735724662
- 113.51334801764777
whill_local_position_xyz:
- 1.642145236070051
- 0.023437381299295516
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.017990378470356706
whill_steering: 0.0
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.888888888888889
- 6.881481481481481
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.003115730746108018
- -0.0004241093466311617
- 0.0036541646342937643
wit_linear_acceleration_xyz:
- 0.031319009924334416
- -0.005268271259845365
- 9.832476279608251
wit_magnetic_field_xyz:
- -0.36100592768054274
- -37.429543474158415
- -31.656394026399955
sim_true_position_xy:
- -127.33512103058742
- 87.12484146927339
sim_true_heading: 1.995574860320393
sim_true_latitude: 34.69578536040196
sim_true_longitude: 137.41861025395212
sim_true_wheel_angular_velo:
- 6.89272923020453
- 6.89228815488731
sim_gnss_error_en:
- 0.63323763945491
- -1.6128171792920993
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
