ublox_latitude: 34.695782
ublox_longitude: 137.418631
wit_EKF_rpy:
- -0.028155448994065732
- -0.10846035053635222
- 113.91978123165335
whill_local_position_xyz:
- 0.14174994571550198
- 0.00010074837944699888
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0015807599986568698
whill_steering: 0.01
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.6814814814814816
- 2.696296296296296
sim_time: 0.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0027076310164323844
- 0.0021954390745537273
- 0.005875536191467649
wit_linear_acceleration_xyz:
- 0.5963438197861671
- -0.0028721214926293193
- 9.807772564075798
wit_magnetic_field_xyz:
- -0.7391661264361622
- -36.07841899969752
- -33.08669050820298
sim_true_position_xy:
- -125.98054089347505
- 87.7336786885392
sim_true_heading: 1.979599747949461
sim_true_latitude: 34.69579084880273
sim_true_longitude: 137.4186250378611
sim_true_wheel_angular_velo:
- 2.690380845389926
- 2.708473702717699
sim_gnss_error_en:
- 0.5464531268169046
- -0.9820413464165132
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
