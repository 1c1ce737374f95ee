ublox_latitude: 34.6947407
ublox_longitude: 137.4204957
wit_EKF_rpy:
- 0.26751447777809556
- -0.15766172194642672
- -9.699687930130663
whill_local_position_xyz:
- 7.339951544856492
- 83.71639057650123
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.1500165902616482
whill_steering: -0.24
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.65925925925926
- 7.800000000000001
sim_time: 79.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00033752221837590193
- -0.0007736258444023356
- -0.26062347964989085
wit_linear_acceleration_xyz:
- -0.017354371793292522
- -0.27746459082864205
- 9.844659660023215
wit_magnetic_field_xyz:
- 40.85141268851007
- 3.1950129458047054
- -32.094643719646825
sim_true_position_xy:
- 44.11306159200853
- -29.179499010919226
sim_true_heading: -0.15936494427338888
sim_true_latitude: 34.694736966647795
sim_true_longitude: 137.42048144753318
sim_true_wheel_angular_velo:
- 8.684806790153836
- 7.839967869678717
sim_gnss_error_en:
- 1.3030653105838352
- 0.4119439895498756
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.24
- 0.99
sim_perturbation: ''
