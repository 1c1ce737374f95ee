ublox_latitude: 34.6946653
ublox_longitude: 137.420532
wit_EKF_rpy:
- 0.09071340844471604
- 0.2691686908843468
- -162.1705406070218
whill_local_position_xyz:
- 38.97162186020206
- 8.608685249679038
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5339742381678618
whill_steering: 0.07
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.355555555555556
sim_time: 42.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003952153761229321
- -0.002226819703621472
- 0.06598048165984548
wit_linear_acceleration_xyz:
- -0.0013467229801019049
- 0.09588556064070204
- 9.747114473677616
wit_magnetic_field_xyz:
- -23.15662314837252
- -2.027808244429743
- -31.704232557457843
sim_true_position_xy:
- 48.91635919799944
- -36.44681625523727
sim_true_heading: -2.8567258376230975
sim_true_latitude: 34.69467145673866
sim_true_longitude: 137.42053387003898
sim_true_wheel_angular_velo:
- 8.19154783147616
- 8.405297905966991
sim_gnss_error_en:
- -0.1757534406973147
- -0.679613778395931
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 1.0
sim_perturbation: ''
