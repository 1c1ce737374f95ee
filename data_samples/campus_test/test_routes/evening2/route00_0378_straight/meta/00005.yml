ublox_latitude: 34.6948298
ublox_longitude: 137.420655
wit_EKF_rpy:
- 0.12468391133282769
- -0.12782957716832175
- -71.79719548032767
whill_local_position_xyz:
- 24.62585361816719
- 88.38475427036424
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07859669232784042
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.22962962962963
- 8.251851851851852
sim_time: 95.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013867722882071123
- -0.0005791290557807494
- -0.03247282459416833
wit_linear_acceleration_xyz:
- -0.01143495290579155
- -0.014964732363146768
- 9.815253651480402
wit_magnetic_field_xyz:
- 16.310729968065665
- 22.56187453000855
- -30.81255870801748
sim_true_position_xy:
- 60.98809983116063
- -20.112677691495108
sim_true_heading: -1.2528987136495418
sim_true_latitude: 34.69481869671886
sim_true_longitude: 137.42066562142872
sim_true_wheel_angular_velo:
- 8.334976085237486
- 8.242317268101825
sim_gnss_error_en:
- -0.9741880803621468
- 1.2284816871317967
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
