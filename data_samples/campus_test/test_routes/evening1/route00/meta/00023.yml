ublox_latitude: 34.6957615
ublox_longitude: 137.4185827
wit_EKF_rpy:
- -0.04771359911596783
- 0.22901620559191432
- 133.0388844106779
whill_local_position_xyz:
- 5.062069412038257
- 0.2928063177001328
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.34245809215369666
whill_steering: 0.41
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.666666666666667
- 7.666666666666667
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003339566922764755
- 0.0033463540429454434
- 0.3106451523995112
wit_linear_acceleration_xyz:
- 0.016440422645583524
- 0.322435307885423
- 9.785854728638274
wit_magnetic_field_xyz:
- -10.506978624068275
- -32.0909349106699
- -33.10713506031653
sim_true_position_xy:
- -130.37988743380552
- 85.51468567719816
sim_true_heading: 2.320856406007449
sim_true_latitude: 34.69577084561299
sim_true_longitude: 137.41857702336813
sim_true_wheel_angular_velo:
- 6.679861222200835
- 7.677918569885985
sim_gnss_error_en:
- 0.5199527291170918
- -1.0355500224694836
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
