ublox_latitude: 34.6946884
ublox_longitude: 137.420498
wit_EKF_rpy:
- -0.12685616454057222
- -0.0204526493765551
- 19.17848270224434
whill_local_position_xyz:
- 5.800435936875634
- 79.65218370781183
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6436106493563252
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.244444444444445
sim_time: 78.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0030077958191076382
- 0.0013501526279054525
- 0.005832705330295194
wit_linear_acceleration_xyz:
- -0.029831608764181585
- -0.0171796135440567
- 9.809660100980716
wit_magnetic_field_xyz:
- 40.94663638364743
- -11.092181409863516
- -32.31628354036786
sim_true_position_xy:
- 44.84930864540034
- -33.17806633785003
sim_true_heading: 0.3045763724038748
sim_true_latitude: 34.694700922378324
sim_true_longitude: 137.42048948268086
sim_true_wheel_angular_velo:
- 8.27169374774732
- 8.285834471660065
sim_gnss_error_en:
- 0.7842597940815625
- -1.3936384188887931
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
