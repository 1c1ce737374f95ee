ublox_latitude: 34.6957807
ublox_longitude: 137.4186245
wit_EKF_rpy:
- -0.10250440201979415
- -0.14034415580977289
- 114.09139735723072
whill_local_position_xyz:
- 1.1201858874810788
- 0.004096560872210058
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.003537302267753334
whill_steering: -0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.496296296296297
- 6.466666666666667
sim_time: 2.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0014154527997534024
- 0.0019281513458183346
- -0.001748567953426381
wit_linear_acceleration_xyz:
- 0.16848004345051895
- -0.02035713245054126
- 9.812545560382306
wit_magnetic_field_xyz:
- -0.6635621612688407
- -36.28606232505134
- -32.89299047090906
sim_true_position_xy:
- -126.86690268535858
- 87.34684815298003
sim_true_heading: 1.9819200026787716
sim_true_latitude: 34.695787361691956
sim_true_longitude: 137.4186153640926
sim_true_wheel_angular_velo:
- 6.506328267199911
- 6.498713099304695
sim_gnss_error_en:
- 0.834613410912353
- -0.7350009689012567
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
