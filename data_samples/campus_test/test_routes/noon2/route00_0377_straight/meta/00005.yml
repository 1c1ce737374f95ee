ublox_latitude: 34.6948271
ublox_longitude: 137.4206791
wit_EKF_rpy:
- 0.14579529452106949
- 0.5390726475286874
- -72.95905426305973
whill_local_position_xyz:
- 23.71045461002703
- 89.34560911904289
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11185644146892153
whill_steering: -0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.051851851851852
- 8.066666666666666
sim_time: 95.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012675132405430094
- -0.002255317478467374
- -0.0039546698283091
wit_linear_acceleration_xyz:
- -0.036594971868656324
- 0.021581199607950567
- 9.793973851855323
wit_magnetic_field_xyz:
- 14.966732825037713
- 22.31787823281666
- -31.530992219047377
sim_true_position_xy:
- 60.93672821531139
- -20.137150037240243
sim_true_heading: -1.253725820370232
sim_true_latitude: 34.69481847612115
sim_true_longitude: 137.42066506075946
sim_true_wheel_angular_velo:
- 8.042883367381286
- 8.034635786089297
sim_gnss_error_en:
- 1.2857826561924164
- 0.9542482519043987
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.96
sim_perturbation: ''
