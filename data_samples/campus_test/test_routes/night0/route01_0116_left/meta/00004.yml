ublox_latitude: 34.6947652
ublox_longitude: 137.4205478
wit_EKF_rpy:
- 0.26245738002085456
- 0.3339904025029408
- 110.34781472892116
whill_local_position_xyz:
- 35.379802921404
- -0.06204078439634292
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.01421824203284586
whill_steering: 0.12
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.62962962962963
- 6.874074074074074
sim_time: 30.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004902998001892092
- -0.0010532763840001636
- 0.04700454067572302
wit_linear_acceleration_xyz:
- -0.035047056745784316
- 0.09124796770477513
- 9.824283465614831
wit_magnetic_field_xyz:
- 1.3188753781111233
- -36.338040136709324
- -31.659309540625344
sim_true_position_xy:
- 49.89004673250059
- -26.85114522991624
sim_true_heading: 1.898338548007497
sim_true_latitude: 34.69475795483385
sim_true_longitude: 137.4205444973694
sim_true_wheel_angular_velo:
- 6.635449127310987
- 6.785844116729961
sim_gnss_error_en:
- 0.29921343770034214
- 0.7987751464687265
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.12
- 0.81
sim_perturbation: ''
