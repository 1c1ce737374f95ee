ublox_latitude: 34.6947379
ublox_longitude: 137.4204973
wit_EKF_rpy:
- 0.2624194450581793
- -0.3133753574177423
- -5.907127357404072
whill_local_position_xyz:
- 7.223157202420111
- 83.43043215482051
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.2162434458759548
whill_steering: -0.26
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.644444444444444
- 7.814814814814815
sim_time: 79.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 8.504968494027509e-05
- -0.0014821783872343039
- -0.26382275403083966
wit_linear_acceleration_xyz:
- -0.0017824094925150864
- -0.2823469147281831
- 9.831377007694753
wit_magnetic_field_xyz:
- 41.83252784962975
- 0.902418764802245
- -32.13645889502481
sim_true_position_xy:
- 44.074031534158216
- -29.486925944125304
sim_true_heading: -0.09312061986163789
sim_true_latitude: 34.694734195414576
sim_true_longitude: 137.42048102154524
sim_true_wheel_angular_velo:
- 8.6945279597347
- 7.843052642396908
sim_gnss_error_en:
- 1.49403554256363
- 0.4104927504873371
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.26
- 0.99
sim_perturbation: ''
