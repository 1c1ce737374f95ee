ublox_latitude: 34.6957986
ublox_longitude: 137.4185979
wit_EKF_rpy:
- 0.1772621426750591
- 0.11392853663787064
- 115.05714545968924
whill_local_position_xyz:
- 3.2164638974643736
- 0.029154167392369524
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.034743928427446086
whill_steering: 0.12
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 7.037037037037037
- 7.296296296296297
sim_time: 4.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009282783080825129
- -0.0009292665277023139
- 0.046484665085946224
wit_linear_acceleration_xyz:
- 0.02498524432717002
- 0.08267911466118896
- 9.786163037407407
wit_magnetic_field_xyz:
- -1.4674512269557567
- -35.74915719129516
- -31.476901468041223
sim_true_position_xy:
- -128.79078669046834
- 86.49010063693339
sim_true_heading: 2.012603829904778
sim_true_latitude: 34.6957796384841
sim_true_longitude: 137.4185943667934
sim_true_wheel_angular_velo:
- 7.117271367111585
- 7.279342454010998
sim_gnss_error_en:
- 0.3225715228637699
- 2.0999572490665166
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
