ublox_latitude: 34.6941261
ublox_longitude: 137.420709
wit_EKF_rpy:
- 0.12483351119003448
- 0.05224834982253044
- 16.823177509006978
whill_local_position_xyz:
- 9.955107326044969
- 13.947868018002978
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6159109929260569
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.325925925925926
- 8.251851851851852
sim_time: 22.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0028886825514557817
- 0.0008096564472655054
- -0.01781437999502866
wit_linear_acceleration_xyz:
- 0.0021525430865970696
- -0.0010630810059845128
- 9.823980651398386
wit_magnetic_field_xyz:
- 40.941387351834706
- -10.186608028304068
- -31.91824106923115
sim_true_position_xy:
- 64.16844834795683
- -96.35502303398312
sim_true_heading: 0.2757228334044539
sim_true_latitude: 34.69413142603826
sim_true_longitude: 137.4207003258228
sim_true_wheel_angular_velo:
- 8.323627213202169
- 8.264986811778561
sim_gnss_error_en:
- 0.7970942172718269
- -0.5862615920198009
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
