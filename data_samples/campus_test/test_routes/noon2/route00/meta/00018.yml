ublox_latitude: 34.6957904
ublox_longitude: 137.4185874
wit_EKF_rpy:
- 0.1196451626780649
- 0.3942423111772342
- 117.54557620986905
whill_local_position_xyz:
- 3.785796813688905
- 0.028160787163354562
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05041107665799371
whill_steering: 0.23
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.074074074074074
- 7.4
sim_time: 4.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003058302249887544
- -0.0036005378268237184
- 0.09909530292844218
wit_linear_acceleration_xyz:
- -0.03407236789529157
- 0.13040919684445082
- 9.795987682624322
wit_magnetic_field_xyz:
- -2.3889319325013596
- -35.8540632118706
- -32.58648909513565
sim_true_position_xy:
- -129.29715190287317
- 86.27429863780803
sim_true_heading: 2.027800199312905
sim_true_latitude: 34.695777693119204
sim_true_longitude: 137.418588840315
sim_true_wheel_angular_velo:
- 7.0606454549816515
- 7.395002571704382
sim_gnss_error_en:
- -0.12944889795664213
- 1.414046822091842
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
