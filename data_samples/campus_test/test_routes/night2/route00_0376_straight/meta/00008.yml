ublox_latitude: 34.6948076
ublox_longitude: 137.4206444
wit_EKF_rpy:
- 0.05881846788254727
- 0.35443930555152686
- -71.94983996073343
whill_local_position_xyz:
- 22.894515666979878
- 88.81844259589556
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08639023721453068
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.385185185185186
- 8.133333333333333
sim_time: 96.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0018550276885585578
- -0.0023844048341125643
- -0.04974544194038669
wit_linear_acceleration_xyz:
- -0.03846434651368828
- -0.05262113117493765
- 9.809967520550007
wit_magnetic_field_xyz:
- 16.378021937191484
- 23.584812687179074
- -31.512682329253824
sim_true_position_xy:
- 59.50170757616423
- -20.583485448606865
sim_true_heading: -1.2545522354670084
sim_true_latitude: 34.69481445280974
sim_true_longitude: 137.42064939897614
sim_true_wheel_angular_velo:
- 8.337861382334818
- 8.174021348225601
sim_gnss_error_en:
- -0.459742187171772
- -0.7584257465389027
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
