ublox_latitude: 34.6942016
ublox_longitude: 137.4206734
wit_EKF_rpy:
- -0.2553612781278436
- 0.2632679059301394
- 18.228709470197476
whill_local_position_xyz:
- 9.555367647666918
- 22.158977583874893
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6367419956267417
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.066666666666666
- 8.318518518518518
sim_time: 29.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007184414290879441
- 0.003388878113388161
- 0.045968212299749595
wit_linear_acceleration_xyz:
- -0.02301550374188778
- 0.013434279121728464
- 9.845054145275038
wit_magnetic_field_xyz:
- 41.220173967687835
- -10.951213701677403
- -31.562900225983586
sim_true_position_xy:
- 61.86146791166953
- -88.53015939438761
sim_true_heading: 0.2974798814636399
sim_true_latitude: 34.69420196176115
sim_true_longitude: 137.4206751483211
sim_true_wheel_angular_velo:
- 8.093445703084457
- 8.238767712011857
sim_gnss_error_en:
- -0.15750449605636563
- -0.04368499761492095
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
