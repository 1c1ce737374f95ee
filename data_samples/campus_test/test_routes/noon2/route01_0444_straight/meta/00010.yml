ublox_latitude: 34.6939576
ublox_longitude: 137.4206563
wit_EKF_rpy:
- 0.11345908306766528
- 0.2235935576556616
- 102.69598097646617
whill_local_position_xyz:
- 52.65944325441489
- 86.97506806098167
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.08678848106789898
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.385185185185186
- 8.207407407407407
sim_time: 113.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006816609599411765
- -0.0026161900868372427
- -0.03178364332643574
wit_linear_acceleration_xyz:
- 0.017457861808484333
- -0.020215388179670356
- 9.762453458494655
wit_magnetic_field_xyz:
- 6.501196390263514
- -36.120301261377826
- -32.21176105492724
sim_true_position_xy:
- 59.5411585796773
- -114.9094488915423
sim_true_heading: 1.7849962874258845
sim_true_latitude: 34.69396417136123
sim_true_longitude: 137.4206498228968
sim_true_wheel_angular_velo:
- 8.32250856394673
- 8.22406227646766
sim_gnss_error_en:
- 0.59419443582643
- -0.7284334747651322
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
