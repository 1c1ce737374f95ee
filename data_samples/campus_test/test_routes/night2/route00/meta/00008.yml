ublox_latitude: 34.6957772
ublox_longitude: 137.4186106
wit_EKF_rpy:
- 0.17341855489574037
- 0.04284832480714043
- 114.19563288304289
whill_local_position_xyz:
- 1.123251239118661
- 0.0072037117091275065
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.01037041354996805
whill_steering: 0.0
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.511111111111111
- 6.474074074074075
sim_time: 2.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -6.47036276830326e-05
- -0.004407974230620043
- 0.006674790458241993
wit_linear_acceleration_xyz:
- 0.1037793672208001
- 0.03561482749758161
- 9.803790014789236
wit_magnetic_field_xyz:
- -0.21611789552853627
- -35.03360446030876
- -32.302023621817646
sim_true_position_xy:
- -126.86588602906997
- 87.34452793466535
sim_true_heading: 1.9881781446109983
sim_true_latitude: 34.69578734077698
sim_true_longitude: 137.41861537518878
sim_true_wheel_angular_velo:
- 6.4896833123525175
- 6.51535805415209
sim_gnss_error_en:
- -0.4366460568246449
- -1.1195146216153429
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
