ublox_latitude: 34.6942174
ublox_longitude: 137.4206594
wit_EKF_rpy:
- 0.12439074073865071
- 0.23241239682192727
- 16.173653119128723
whill_local_position_xyz:
- 9.309969698011818
- 25.06193717538884
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6379347526553678
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 7.059259259259259
- 6.948148148148149
sim_time: 33.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.000657702901844861
- -0.003216978700556465
- 0.0025446533755388244
wit_linear_acceleration_xyz:
- 0.282455309486345
- 0.02206290022491382
- 9.8035149106814
wit_magnetic_field_xyz:
- 41.15728183441291
- -10.358647763190588
- -32.33225292750342
sim_true_position_xy:
- 60.93061562912891
- -85.71221613366342
sim_true_heading: 0.3010045991527477
sim_true_latitude: 34.69422736357122
sim_true_longitude: 137.42066498931888
sim_true_wheel_angular_velo:
- 6.988961588262169
- 6.995485102847589
sim_gnss_error_en:
- -0.513800518830232
- -1.1016710437824944
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
