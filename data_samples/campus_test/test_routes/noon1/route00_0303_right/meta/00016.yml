ublox_latitude: 34.6947475
ublox_longitude: 137.4204974
wit_EKF_rpy:
- 0.19725702291383918
- 0.23091368741107543
- -16.987954598999575
whill_local_position_xyz:
- 7.627648263833092
- 84.26199600446043
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.0230323763478768
whill_steering: -0.19
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.622222222222222
- 7.844444444444445
sim_time: 79.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0004647776178120308
- -0.0005211575778846165
- -0.24018443865046268
wit_linear_acceleration_xyz:
- -0.017426258505666627
- -0.2644789979744109
- 9.837722800680648
wit_magnetic_field_xyz:
- 39.1774714477193
- 6.843555201292234
- -31.855946364142383
sim_true_position_xy:
- 44.25040399778974
- -28.575964741306045
sim_true_heading: -0.2861445247972214
sim_true_latitude: 34.69474240707357
sim_true_longitude: 137.42048294651227
sim_true_wheel_angular_velo:
- 8.639724090230473
- 7.871042932549127
sim_gnss_error_en:
- 1.3238960056724396
- 0.5616063039822116
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.19
- 0.98
sim_perturbation: ''
