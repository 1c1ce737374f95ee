ublox_latitude: 34.6941885
ublox_longitude: 137.4206846
wit_EKF_rpy:
- 0.17185817327690575
- 0.1781461369618624
- 18.681224805713292
whill_local_position_xyz:
- 9.571836036775599
- 20.10244917155806
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6474437208971637
whill_steering: 0.02
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.088888888888889
- 8.162962962962963
sim_time: 27.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013987561951838913
- -0.0006227275535090482
- 0.015405043969623335
wit_linear_acceleration_xyz:
- -0.008288246255427229
- 0.04754084351409182
- 9.812772858657661
wit_magnetic_field_xyz:
- 40.329480893717644
- -11.53719520836322
- -31.53006330555606
sim_true_position_xy:
- 62.38810319509321
- -90.4403335834093
sim_true_heading: 0.30654428917467547
sim_true_latitude: 34.69418474286742
sim_true_longitude: 137.42068089581164
sim_true_wheel_angular_velo:
- 8.10681289198235
- 8.150458059784237
sim_gnss_error_en:
- 0.3385103896109968
- 0.413792534747681
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.97
sim_perturbation: ''
