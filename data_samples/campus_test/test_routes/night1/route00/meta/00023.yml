ublox_latitude: 34.6957739
ublox_longitude: 137.4185723
wit_EKF_rpy:
- -0.16284959524423295
- 0.2838562127424374
- 135.13256060257845
whill_local_position_xyz:
- 5.099673140434243
- 0.25041747805428594
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.37033276863542497
whill_steering: 0.39
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.651851851851852
- 7.777777777777778
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0018869291375861372
- 0.0007741760057036937
- 0.32906389487435506
wit_linear_acceleration_xyz:
- -0.015363796328649884
- 0.32957624349376274
- 9.829293076741372
wit_magnetic_field_xyz:
- -11.288489550696946
- -30.93337668806192
- -32.667788567783404
sim_true_position_xy:
- -130.41066269774907
- 85.54521902692191
sim_true_heading: 2.3497491387471747
sim_true_latitude: 34.69577112084543
sim_true_longitude: 137.41857668747969
sim_true_wheel_angular_velo:
- 6.67198416202514
- 7.729280268431808
sim_gnss_error_en:
- -0.3995334180612278
- 0.312982592102182
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
