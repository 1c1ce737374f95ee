ublox_latitude: 34.6947553
ublox_longitude: 137.4205289
wit_EKF_rpy:
- 0.26856101651293496
- 0.4905858318044038
- 125.98474467940956
whill_local_position_xyz:
- 37.13610056473533
- 0.143959601367148
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.2876612741945584
whill_steering: 0.37
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.266666666666667
- 7.274074074074075
sim_time: 31.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00028348920364348776
- -0.0006470301389470514
- 0.2727665546633054
wit_linear_acceleration_xyz:
- -0.05080927272075039
- 0.32167742242294234
- 9.82671148828982
wit_magnetic_field_xyz:
- -6.459860836405154
- -34.01867418085082
- -31.54286330442538
sim_true_position_xy:
- 48.292334608962626
- -27.584194324546306
sim_true_heading: 2.171853018764123
sim_true_latitude: 34.6947513469949
sim_true_longitude: 137.4205270599807
sim_true_wheel_angular_velo:
- 6.295212340694118
- 7.173530152744415
sim_gnss_error_en:
- 0.16637410171280645
- 0.4353327131542226
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.37
- 0.81
sim_perturbation: ''
