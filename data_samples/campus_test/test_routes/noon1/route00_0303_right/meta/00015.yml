ublox_latitude: 34.6947468
ublox_longitude: 137.4204941
wit_EKF_rpy:
- 0.23938437920973885
- 0.13337089969309737
- -13.419197044967303
whill_local_position_xyz:
- 7.475086513524513
- 83.99372238900888
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.0850531947453708
whill_steering: -0.21
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.622222222222222
- 7.82962962962963
sim_time: 79.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0017316830176446784
- -0.0015986408444904772
- -0.25507917429219223
wit_linear_acceleration_xyz:
- -0.03402475482383541
- -0.27532236973683316
- 9.84353596772444
wit_magnetic_field_xyz:
- 40.21973897254051
- 5.621212316351563
- -31.948268879596636
sim_true_position_xy:
- 44.17215544509053
- -28.87548857548295
sim_true_heading: -0.2242743659203601
sim_true_latitude: 34.69473970708285
sim_true_longitude: 137.42048209249612
sim_true_wheel_angular_velo:
- 8.667493900359476
- 7.8488385620015375
sim_gnss_error_en:
- 1.102538356063102
- 0.7863891076149632
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.21
- 0.99
sim_perturbation: ''
