ublox_latitude: 34.6945147
ublox_longitude: 137.4205752
wit_EKF_rpy:
- 0.23375191363777434
- 0.40893059026866374
- 16.715976510188547
whill_local_position_xyz:
- 7.896920434636459
- 58.21338035530554
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6171042658964765
whill_steering: -0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.244444444444445
sim_time: 58.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003944793218899239
- -0.000334944380710899
- -0.012132886385369758
wit_linear_acceleration_xyz:
- -0.04810488801285344
- 0.02354294748277405
- 9.853370584770396
wit_magnetic_field_xyz:
- 41.011327956477466
- -11.129145094408255
- -31.699826044131388
sim_true_position_xy:
- 51.17704866643563
- -53.78239164928644
sim_true_heading: 0.3002035510900649
sim_true_latitude: 34.69451518875565
sim_true_longitude: 137.42055854201044
sim_true_wheel_angular_velo:
- 8.307053308098203
- 8.264515745684653
sim_gnss_error_en:
- 1.5243444263522195
- -0.05839314835011905
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 1.0
sim_perturbation: ''
