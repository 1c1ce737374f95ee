ublox_latitude: 34.6948558
ublox_longitude: 137.4207959
wit_EKF_rpy:
- 0.007341969614040094
- -0.04030386647202008
- -71.21166679502257
whill_local_position_xyz:
- 36.682834248512606
- 89.22650120396605
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08864284517624849
whill_steering: 0.0
whill_throttle: 0.2
whill_LR_wheel_angular_velo:
- 0.1925925925925926
- 0.1925925925925926
sim_time: 107.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013452933518088906
- -0.0015613103632709261
- -0.0010350092005557883
wit_linear_acceleration_xyz:
- -0.07089113496129446
- 0.0013137729897942756
- 9.790016060904751
wit_magnetic_field_xyz:
- 16.49918913609451
- 22.750182735586034
- -30.43034319517664
sim_true_position_xy:
- 72.58415499459377
- -16.412185691771676
sim_true_heading: -1.242986136383573
sim_true_latitude: 34.694852053261904
sim_true_longitude: 137.42079218058063
sim_true_wheel_angular_velo:
- 0.18868798991475155
- 0.1898287606938858
sim_gnss_error_en:
- 0.3437344559115558
- 0.41419419415314374
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.2
sim_perturbation: ''
