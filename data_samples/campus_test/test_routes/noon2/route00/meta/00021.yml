ublox_latitude: 34.6957881
ublox_longitude: 137.4185882
wit_EKF_rpy:
- 0.147503872404538
- -0.04438875809256002
- 124.900699737755
whill_local_position_xyz:
- 4.5934194283628065
- 0.11500384142643039
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.18153659347910445
whill_steering: 0.39
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.814814814814815
- 7.592592592592593
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00024306394070172167
- -0.0033348944856455838
- 0.23717878009046744
wit_linear_acceleration_xyz:
- -0.02574346839020806
- 0.2833787314471519
- 9.796753027551642
wit_magnetic_field_xyz:
- -6.6884834576953685
- -34.41955399869506
- -33.10513555168532
sim_true_position_xy:
- -130.00412503168388
- 85.87567565829933
sim_true_heading: 2.158491027988875
sim_true_latitude: 34.6957740997279
sim_true_longitude: 137.41858112441378
sim_true_wheel_angular_velo:
- 6.804526642264485
- 7.5885326727153615
sim_gnss_error_en:
- 0.6519165244708862
- 1.5535158158918243
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
