ublox_latitude: 34.6945272
ublox_longitude: 137.4205712
wit_EKF_rpy:
- 0.4044180421219337
- -0.0006566111102011089
- 15.974900960534903
whill_local_position_xyz:
- 7.847887416838022
- 59.452984667699184
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.604195014034291
whill_steering: 0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.274074074074074
sim_time: 59.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002085925568087658
- 0.00033398663519698104
- -0.006329880599384367
wit_linear_acceleration_xyz:
- -0.033220281650886314
- 0.06012059086789448
- 9.864625825685374
wit_magnetic_field_xyz:
- 42.283951502260166
- -10.13157488464186
- -32.63695640284329
sim_true_position_xy:
- 50.81680510834533
- -52.591165774887784
sim_true_heading: 0.287900385254805
sim_true_latitude: 34.69452592682706
sim_true_longitude: 137.42055461041417
sim_true_wheel_angular_velo:
- 8.320471745194585
- 8.303551067235759
sim_gnss_error_en:
- 1.5163379493031224
- 0.14628708520692996
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 1.0
sim_perturbation: ''
