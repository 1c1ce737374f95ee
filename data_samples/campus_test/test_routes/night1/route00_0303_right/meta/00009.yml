ublox_latitude: 34.694718
ublox_longitude: 137.420479
wit_EKF_rpy:
- -0.09720990772970017
- -0.06312480950263322
- 6.340044323078641
whill_local_position_xyz:
- 6.258890771895751
- 82.86950103467657
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.450677497409808
whill_steering: -0.27
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.6
- 8.05925925925926
sim_time: 78.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014794943820472136
- 0.0016950543642043805
- -0.1906312810641002
wit_linear_acceleration_xyz:
- 0.01084825623712736
- -0.25382121023380017
- 9.846495478963666
wit_magnetic_field_xyz:
- 41.676360575929465
- -5.279733775975571
- -32.25509891605512
sim_true_position_xy:
- 44.11511843981689
- -30.429329403951243
sim_true_heading: 0.12458601538701553
sim_true_latitude: 34.69472570031662
sim_true_longitude: 137.42048146991624
sim_true_wheel_angular_velo:
- 8.618261394712285
- 8.00568402271502
sim_gnss_error_en:
- -0.22910722581235812
- -0.8561543842326015
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.27
- 0.99
sim_perturbation: ''
