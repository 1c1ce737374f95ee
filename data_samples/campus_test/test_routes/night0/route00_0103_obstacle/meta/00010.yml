ublox_latitude: 34.6941944
ublox_longitude: 137.4206745
wit_EKF_rpy:
- -0.1986916002538691
- -0.008815459411489786
- 16.46724152000924
whill_local_position_xyz:
- 9.601334221992678
- 21.23932850836435
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6060641856725237
whill_steering: 0.05
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.081481481481482
- 8.281481481481482
sim_time: 28.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00024567380152407255
- 0.004767535171487849
- 0.03373795615793294
wit_linear_acceleration_xyz:
- -0.020706498364556496
- 0.008105942102058667
- 9.851336501679242
wit_magnetic_field_xyz:
- 41.01348339872079
- -9.700751322665369
- -30.82888043310909
sim_true_position_xy:
- 62.11661458029361
- -89.41260161518905
sim_true_heading: 0.26683361240689063
sim_true_latitude: 34.69419400715669
sim_true_longitude: 137.42067793289505
sim_true_wheel_angular_velo:
- 8.110327828685877
- 8.219096605915944
sim_gnss_error_en:
- -0.3185691727011768
- 0.03813612157333447
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.98
sim_perturbation: ''
