ublox_latitude: 34.6944919
ublox_longitude: 137.4205689
wit_EKF_rpy:
- -0.1334134664160321
- 0.18916294141072937
- 20.60944927597869
whill_local_position_xyz:
- 7.338460893542549
- 55.950220015832045
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6606525883316816
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.185185185185185
sim_time: 58.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002106816451591157
- 0.0025549128708978234
- 0.02489951628713977
wit_linear_acceleration_xyz:
- -0.010108762969372166
- 0.005505646235721478
- 9.792706926682731
wit_magnetic_field_xyz:
- 40.537648973535305
- -12.244954027560734
- -32.65087965308742
sim_true_position_xy:
- 51.83254586923612
- -55.95427827982192
sim_true_heading: 0.3237425141601049
sim_true_latitude: 34.694495610710376
sim_true_longitude: 137.42056569591864
sim_true_wheel_angular_velo:
- 8.14237406256708
- 8.214295363779947
sim_gnss_error_en:
- 0.2939748785112759
- -0.41228573984638706
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
