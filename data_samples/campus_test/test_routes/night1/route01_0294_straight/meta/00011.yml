ublox_latitude: 34.6942766
ublox_longitude: 137.420675
wit_EKF_rpy:
- -0.010090740182326679
- -0.5232428075163887
- -164.04628506656144
whill_local_position_xyz:
- 39.500613102809645
- 52.97273665740435
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5607465391841069
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.222222222222223
sim_time: 76.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002769085839349034
- -0.0007849081348765428
- 0.005838124160512739
wit_linear_acceleration_xyz:
- 0.0008930225107128369
- 0.0068727047239134625
- 9.83096459284493
wit_magnetic_field_xyz:
- -23.083442619505377
- -3.185983956425788
- -30.571698348734156
sim_true_position_xy:
- 61.92268754103312
- -78.76901340845708
sim_true_heading: -2.8457941586279545
sim_true_latitude: 34.69428995154539
sim_true_longitude: 137.4206758171797
sim_true_wheel_angular_velo:
- 8.226106872072565
- 8.248221325256232
sim_gnss_error_en:
- -0.07182035158241362
- -1.4863244628553876
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
