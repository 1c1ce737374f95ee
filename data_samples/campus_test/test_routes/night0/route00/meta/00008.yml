ublox_latitude: 34.695791
ublox_longitude: 137.4186174
wit_EKF_rpy:
- -0.03483993222745846
- 0.16118168508595404
- 113.52034434630949
whill_local_position_xyz:
- 1.121054601713266
- -0.0008629574170319268
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.003141021976418858
whill_steering: 0.0
whill_throttle: 0.83
whill_LR_wheel_angular_velo:
- 6.414814814814815
- 6.503703703703704
sim_time: 2.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.000707303334043317
- 0.002822046500679182
- -0.004399202280531145
wit_linear_acceleration_xyz:
- 0.12788771105712157
- -0.010114550697070478
- 9.835151197656455
wit_magnetic_field_xyz:
- 0.35823110831394767
- -35.7995673095542
- -31.75662692323347
sim_true_position_xy:
- -126.86521312437046
- 87.35306900743456
sim_true_heading: 1.9752285736984607
sim_true_latitude: 34.69578741776874
sim_true_longitude: 137.41861538253164
sim_true_wheel_angular_velo:
- 6.4490265229907635
- 6.437098976323876
sim_gnss_error_en:
- 0.18825823762793736
- 0.40262161020503956
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
