ublox_latitude: 34.6939557
ublox_longitude: 137.4206253
wit_EKF_rpy:
- 0.11534663175420617
- 0.13408904294183485
- 103.72566652104531
whill_local_position_xyz:
- 55.42245016109026
- 86.73097781698098
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.06357967329444043
whill_steering: 0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.207407407407407
sim_time: 115.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00043464889091974
- -0.0029327087034295225
- 0.038066723990555294
wit_linear_acceleration_xyz:
- -0.0006401254418512674
- 0.06615813804001572
- 9.768963639719166
wit_magnetic_field_xyz:
- 6.316211678973263
- -36.00784549069746
- -32.183748329501334
sim_true_position_xy:
- 56.833400057367925
- -115.49482106014251
sim_true_heading: 1.8080549489482323
sim_true_latitude: 34.69395889480125
sim_true_longitude: 137.4206202708042
sim_true_wheel_angular_velo:
- 8.087829473639937
- 8.213070324708342
sim_gnss_error_en:
- 0.4585222956680277
- -0.35664159881637464
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.98
sim_perturbation: ''
