ublox_latitude: 34.6942793
ublox_longitude: 137.420674
wit_EKF_rpy:
- -0.3675562568071957
- -0.08972989918600954
- -164.22479182432147
whill_local_position_xyz:
- 39.396999126351396
- 53.080451081379266
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5497281265504377
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.281481481481482
sim_time: 78.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0033254832659789604
- 0.0012279807336700902
- -0.005593672075560834
wit_linear_acceleration_xyz:
- 0.026514127568654938
- -0.07319190845976303
- 9.835171576032769
wit_magnetic_field_xyz:
- -22.707911940819745
- -3.6068078880734524
- -31.546148163708317
sim_true_position_xy:
- 61.838385340009864
- -78.54909176075161
sim_true_heading: -2.8616328416770354
sim_true_latitude: 34.6942919339877
sim_true_longitude: 137.4206748971311
sim_true_wheel_angular_velo:
- 8.226856048300574
- 8.200110144412518
sim_gnss_error_en:
- -0.07830345172921149
- -1.399271350395094
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
