ublox_latitude: 34.694669
ublox_longitude: 137.42054
wit_EKF_rpy:
- 0.3307695310469557
- -0.002533210468751713
- -159.1236544102643
whill_local_position_xyz:
- 39.29180135564528
- 9.949670364810343
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.608240482621858
whill_steering: -0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.118518518518519
- 8.311111111111112
sim_time: 41.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005169133753787836
- -0.0008662285973700993
- 0.030950684682183198
wit_linear_acceleration_xyz:
- -0.03289875138499108
- 0.09251487399990674
- 9.829146397039809
wit_magnetic_field_xyz:
- -22.822555366668656
- -1.5899099047779202
- -30.53510463632581
sim_true_position_xy:
- 49.2594129123175
- -37.51503889761062
sim_true_heading: -2.790290777136463
sim_true_latitude: 34.69466182745557
sim_true_longitude: 137.42053761404316
sim_true_wheel_angular_velo:
- 8.137051159923788
- 8.223147578486092
sim_gnss_error_en:
- 0.21435055694050123
- 0.7959216812203224
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.98
sim_perturbation: ''
