ublox_latitude: 34.6939771
ublox_longitude: 137.4206724
wit_EKF_rpy:
- 0.24755345995616265
- 0.21554160709319867
- 107.7781457224589
whill_local_position_xyz:
- 49.74715261617104
- 87.63280062380889
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0047415386809766345
whill_steering: -0.08
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.348148148148148
- 8.14074074074074
sim_time: 110.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0015179063954127436
- 0.0016480914206288676
- -0.040055733339987507
wit_linear_acceleration_xyz:
- -0.025726788183627218
- -0.0070661081096915455
- 9.792199877371184
wit_magnetic_field_xyz:
- 3.9689646494979134
- -34.64996024214716
- -32.23668253836353
sim_true_position_xy:
- 61.61350563907541
- -114.37536169034908
sim_true_heading: 1.8574590925788534
sim_true_latitude: 34.693968985654976
sim_true_longitude: 137.42067244020757
sim_true_wheel_angular_velo:
- 8.2627190998285
- 8.137804518200358
sim_gnss_error_en:
- -0.001279724400242304
- 0.8964789250473708
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.08
- 0.99
sim_perturbation: ''
