ublox_latitude: 34.6942869
ublox_longitude: 137.420673
wit_EKF_rpy:
- 0.0804775467065816
- 0.11134746852042945
- -164.07001048577143
whill_local_position_xyz:
- 39.81137693794218
- 52.6785760519629
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.54044448218687
whill_steering: 0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.444444444444445
- 8.266666666666667
sim_time: 75.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004169218849332161
- 0.002144848586421467
- 0.008193785558620855
wit_linear_acceleration_xyz:
- 0.01420545174193076
- 0.02394175841086859
- 9.842562565506435
wit_magnetic_field_xyz:
- -23.02591550626686
- -3.4081717060041323
- -30.9775790533441
sim_true_position_xy:
- 61.70466066936248
- -78.09520428624828
sim_true_heading: -2.8597667106127584
sim_true_latitude: 34.694296025468475
sim_true_longitude: 137.4206734377084
sim_true_wheel_angular_velo:
- 8.295975290504275
- 8.325943354273496
sim_gnss_error_en:
- -0.0382938730150873
- -1.0145383031335133
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 1.0
sim_perturbation: ''
