ublox_latitude: 34.6948059
ublox_longitude: 137.4206297
wit_EKF_rpy:
- 0.19625001502254694
- 0.11058548387704502
- -69.87924111189535
whill_local_position_xyz:
- 21.363008587884817
- 88.64830377247401
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1230440930010158
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.103703703703705
sim_time: 94.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001517903279812465
- -0.0036329822159068678
- 0.005381307599061261
wit_linear_acceleration_xyz:
- -0.018892252181370008
- 0.03906813510983017
- 9.788252343609269
wit_magnetic_field_xyz:
- 16.878770094786663
- 22.74237623162836
- -31.620375480280988
sim_true_position_xy:
- 58.0500374319181
- -21.09792771796443
sim_true_heading: -1.2179058663541142
sim_true_latitude: 34.69480981556244
sim_true_longitude: 137.42063355547776
sim_true_wheel_angular_velo:
- 8.140347673379877
- 8.154393670668556
sim_gnss_error_en:
- -0.3555536055386543
- -0.4391249827211685
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
