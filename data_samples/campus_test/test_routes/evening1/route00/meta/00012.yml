ublox_latitude: 34.6957779
ublox_longitude: 137.4186137
wit_EKF_rpy:
- -0.019475028659052193
- -0.2822523465192885
- 113.89956872995818
whill_local_position_xyz:
- 2.1416283189144583
- 0.005950253454956217
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0013714987197288465
whill_steering: 0.03
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.962962962962963
- 6.992592592592593
sim_time: 3.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0026105266910966133
- 0.0027404577641711157
- 0.005574516047520166
wit_linear_acceleration_xyz:
- 0.03714050303934318
- 0.0007690545441937473
- 9.794750535109719
wit_magnetic_field_xyz:
- -0.35715811138562453
- -36.259330827046
- -32.70727373542583
sim_true_position_xy:
- -127.80506622281096
- 86.93974851683458
sim_true_heading: 1.9797585063175065
sim_true_latitude: 34.69578369186248
sim_true_longitude: 137.4186051249594
sim_true_wheel_angular_velo:
- 7.005746652685036
- 7.022992798716564
sim_gnss_error_en:
- 0.7819197186046597
- -0.6478927615418323
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
