ublox_latitude: 34.6957945
ublox_longitude: 137.4186178
wit_EKF_rpy:
- 0.010023672459346192
- -0.03791537370755744
- 113.59796045251765
whill_local_position_xyz:
- 0.013305555550922357
- -3.091649999310991e-07
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 2.7694027524077675e-06
whill_steering: 0.0
whill_throttle: 0.4
whill_LR_wheel_angular_velo:
- 0.5555555555555556
- 0.562962962962963
sim_time: 0.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0018029732815489476
- 0.0026451540962781042
- -0.0003732182254362027
wit_linear_acceleration_xyz:
- 0.28428690763965486
- 0.0017199315294231686
- 9.836263572620608
wit_magnetic_field_xyz:
- -0.45462921495894276
- -35.28335068527322
- -33.27667206338597
sim_true_position_xy:
- -125.86977780688538
- 87.78155024773766
sim_true_heading: 1.9779921586984184
sim_true_latitude: 34.69579128034431
sim_true_longitude: 137.4186262467315
sim_true_wheel_angular_velo:
- 0.5679322829992601
- 0.5679322829992601
sim_gnss_error_en:
- -0.7699263207255959
- 0.3520491230970367
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
