ublox_latitude: 34.6957938
ublox_longitude: 137.41862
wit_EKF_rpy:
- -0.04168401421443842
- 0.13984017279315666
- 113.51903189566875
whill_local_position_xyz:
- 0.05691666624037968
- -6.089964290732665e-06
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.00014397212539003686
whill_steering: -0.01
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.5037037037037038
- 1.5185185185185186
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0023192792017665384
- 0.0019380636783535164
- 0.00043302548616351187
wit_linear_acceleration_xyz:
- 0.47594959548545246
- -0.007037995084656639
- 9.8539893501181
wit_magnetic_field_xyz:
- -0.35104099321555915
- -35.1698580929088
- -33.044563172747324
sim_true_position_xy:
- -125.90668142410404
- 87.76563366719341
sim_true_heading: 1.9779921586984184
sim_true_latitude: 34.69579113686314
sim_true_longitude: 137.41862584396472
sim_true_wheel_angular_velo:
- 1.5102686021541294
- 1.5102686021541294
sim_gnss_error_en:
- -0.5343284399228356
- 0.2899086608123947
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
