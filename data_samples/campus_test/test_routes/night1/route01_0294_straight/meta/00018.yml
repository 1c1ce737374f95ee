ublox_latitude: 34.6942641
ublox_longitude: 137.4206784
wit_EKF_rpy:
- -0.07746368280988766
- 0.0510340613373216
- -163.8188058483524
whill_local_position_xyz:
- 39.51414068798589
- 55.1018583535358
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.564710382229464
whill_steering: -0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.037037037037038
- 7.985185185185186
sim_time: 78.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003043767659329011
- -0.0018486013422655896
- -0.004511240037440913
wit_linear_acceleration_xyz:
- -0.008737110156743961
- -0.017274908184515277
- 9.809114424694192
wit_magnetic_field_xyz:
- -22.179326312248698
- -2.5734566604443914
- -30.35848449064661
sim_true_position_xy:
- 62.55178823663614
- -80.80635580446392
sim_true_heading: -2.841909575233064
sim_true_latitude: 34.694271586314684
sim_true_longitude: 137.42068268296248
sim_true_wheel_angular_velo:
- 8.02355793256854
- 8.011621274312795
sim_gnss_error_en:
- -0.39218948031607803
- -0.8325123903473282
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.97
sim_perturbation: ''
