ublox_latitude: 34.6946697
ublox_longitude: 137.4205446
wit_EKF_rpy:
- 0.029188173744107756
- 0.08629986266786992
- -166.20297378112897
whill_local_position_xyz:
- 38.99443186868353
- 7.9160765443003855
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4981485329004558
whill_steering: 0.07
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.118518518518519
sim_time: 39.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0033773871501564558
- -0.001116286189617435
- 0.013343472046098879
wit_linear_acceleration_xyz:
- -0.014808158950863522
- 0.0241933975417624
- 9.83135120151603
wit_magnetic_field_xyz:
- -22.751997424484838
- -4.442099440457753
- -31.00473444233133
sim_true_position_xy:
- 48.66965804755466
- -35.51317304647995
sim_true_heading: -2.904669580922097
sim_true_latitude: 34.694679872879256
sim_true_longitude: 137.42053117761202
sim_true_wheel_angular_velo:
- 8.09245929591002
- 8.148576001329015
sim_gnss_error_en:
- 1.2269445275528221
- -1.1300706565877856
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 0.99
sim_perturbation: ''
