ublox_latitude: 34.6948282
ublox_longitude: 137.4207014
wit_EKF_rpy:
- -0.030587062067435698
- 0.09279345042183887
- -73.79905583088103
whill_local_position_xyz:
- 25.810722626360718
- 89.57039890646612
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09998634929634641
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.096296296296297
- 8.088888888888889
sim_time: 97.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0018550822051148575
- -0.0030467527113460986
- -0.006920019854264557
wit_linear_acceleration_xyz:
- -0.026939694114099473
- -0.012187550016548657
- 9.773427709219565
wit_magnetic_field_xyz:
- 15.02368597174811
- 22.048045598930877
- -31.258834119842383
sim_true_position_xy:
- 62.94554197519524
- -19.49069658590114
sim_true_heading: -1.2665577979874991
sim_true_latitude: 34.694824303317034
sim_true_longitude: 137.4206869849122
sim_true_wheel_angular_velo:
- 8.10799292425446
- 8.088182556921238
sim_gnss_error_en:
- 1.3174797299988041
- 0.43250199709459636
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
