ublox_latitude: 34.6957678
ublox_longitude: 137.41858
wit_EKF_rpy:
- 0.17137352407795356
- 0.08188733480871663
- 120.6553737072187
whill_local_position_xyz:
- 4.270185006729882
- 0.08475022721399085
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1268577405267936
whill_steering: 0.31
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.948148148148149
- 7.45925925925926
sim_time: 5.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008887566561580629
- -0.0018997198535842992
- 0.19416613921016398
wit_linear_acceleration_xyz:
- -0.013991483989566261
- 0.23737847972258327
- 9.789656140063048
wit_magnetic_field_xyz:
- -3.462348247450717
- -34.219240257738925
- -32.653224411781636
sim_true_position_xy:
- -129.7223252531962
- 86.02801964576116
sim_true_heading: 2.105075207407067
sim_true_latitude: 34.695775473036
sim_true_longitude: 137.41858419997607
sim_true_wheel_angular_velo:
- 6.885048588374486
- 7.513938995261691
sim_gnss_error_en:
- -0.3836555506520629
- -0.8492432699018817
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
