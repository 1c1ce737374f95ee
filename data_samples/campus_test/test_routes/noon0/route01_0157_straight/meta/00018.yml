ublox_latitude: 34.6946469
ublox_longitude: 137.4205404
wit_EKF_rpy:
- 0.15733232479243167
- 0.01406378860267539
- -159.1778927827815
whill_local_position_xyz:
- 38.96919903912737
- 10.466221228003628
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5862002566649234
whill_steering: -0.06
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.22962962962963
sim_time: 43.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0023461032454729133
- -0.0024578089790182472
- -0.014975333228527073
wit_linear_acceleration_xyz:
- -0.024618581470782483
- 0.006785342850791104
- 9.762714344812268
wit_magnetic_field_xyz:
- -23.033643685748817
- -0.9244260153233076
- -30.937905890387498
sim_true_position_xy:
- 49.508615849571626
- -38.21505877235097
sim_true_heading: -2.803958672659659
sim_true_latitude: 34.694655517262724
sim_true_longitude: 137.4205403337869
sim_true_wheel_angular_velo:
- 8.331798132462218
- 8.277456660481391
sim_gnss_error_en:
- 0.004482689937356565
- -0.9546386202483468
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 1.0
sim_perturbation: ''
