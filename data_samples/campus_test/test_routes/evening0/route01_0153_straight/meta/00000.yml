ublox_latitude: 34.694687
ublox_longitude: 137.4205395
wit_EKF_rpy:
- -0.04336379848353432
- 0.4100606126700721
- -164.24107218172546
whill_local_position_xyz:
- 38.89794227487847
- 6.407417561719788
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5325437438209215
whill_steering: -0.04
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 7.881481481481482
sim_time: 38.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016618334990496056
- -0.003738936263733996
- -0.06268258669566906
wit_linear_acceleration_xyz:
- -0.014642186827468966
- -0.07993595619323612
- 9.80821961964826
wit_magnetic_field_xyz:
- -22.823541957937532
- -3.3188176306403085
- -30.616536676676827
sim_true_position_xy:
- 48.30201659041046
- -34.047316065888815
sim_true_heading: -2.8701287564257227
sim_true_latitude: 34.694693086553734
sim_true_longitude: 137.42052716527985
sim_true_wheel_angular_velo:
- 8.100947329588958
- 7.906179637693959
sim_gnss_error_en:
- 1.128378173025784
- -0.6741167542552222
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.97
sim_perturbation: ''
