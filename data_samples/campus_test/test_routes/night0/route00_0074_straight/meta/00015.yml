ublox_latitude: 34.6941303
ublox_longitude: 137.4206988
wit_EKF_rpy:
- -0.1598710108199225
- 0.10673542155116741
- 16.34688070141974
whill_local_position_xyz:
- 10.015167627488568
- 13.889546555550323
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.606358370210711
whill_steering: 0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.37037037037037
sim_time: 22.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006206907719218228
- 0.002724815273258427
- -0.00889260561822078
wit_linear_acceleration_xyz:
- -0.029446001137151637
- -0.03738424295863454
- 9.842154520084271
wit_magnetic_field_xyz:
- 40.916272903207165
- -10.019323011125683
- -31.403217533495557
sim_true_position_xy:
- 64.2031607070697
- -96.45523146740221
sim_true_heading: 0.26732715642243843
sim_true_latitude: 34.69413052272832
sim_true_longitude: 137.42070070466116
sim_true_wheel_angular_velo:
- 8.327660272614349
- 8.30046348176146
sim_gnss_error_en:
- -0.17859140694844575
- -0.028028700209456525
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 1.0
sim_perturbation: ''
