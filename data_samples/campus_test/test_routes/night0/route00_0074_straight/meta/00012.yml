ublox_latitude: 34.6941256
ublox_longitude: 137.420702
wit_EKF_rpy:
- -0.21970150673184988
- 0.4201212928779332
- 17.55883129299113
whill_local_position_xyz:
- 10.056028506544685
- 12.95506815732856
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6270495529479563
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.266666666666667
sim_time: 21.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014056157530185293
- 0.004197327587060532
- -0.04438574227174051
wit_linear_acceleration_xyz:
- -0.05004150797266639
- -0.09168298173313078
- 9.855016109751379
wit_magnetic_field_xyz:
- 41.21893505150652
- -10.773006117464682
- -30.997081428878285
sim_true_position_xy:
- 64.45700663675383
- -97.35320426200725
sim_true_heading: 0.28809605027074303
sim_true_latitude: 34.69412242812619
sim_true_longitude: 137.42070347503306
sim_true_wheel_angular_velo:
- 8.335051454451355
- 8.197087229740848
sim_gnss_error_en:
- -0.13205441191527184
- 0.3565509962938857
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
