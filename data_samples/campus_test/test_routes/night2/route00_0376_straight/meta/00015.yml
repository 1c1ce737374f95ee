ublox_latitude: 34.6948148
ublox_longitude: 137.4206676
wit_EKF_rpy:
- 0.13596916153998706
- 0.3390322366773534
- -73.2771885437129
whill_local_position_xyz:
- 25.062313277480328
- 88.95338102651752
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06144574419229927
whill_steering: 0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.296296296296296
- 8.274074074074074
sim_time: 97.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006776537401471284
- -0.004475351626666809
- 0.025246173423332137
wit_linear_acceleration_xyz:
- -0.0358316135107802
- 0.053658088650597464
- 9.810841639587203
wit_magnetic_field_xyz:
- 15.258839538816835
- 23.414123850914518
- -31.265587470657696
sim_true_position_xy:
- 61.58183235806345
- -19.958249076300092
sim_true_heading: -1.2796729071675075
sim_true_latitude: 34.69482008874729
sim_true_longitude: 137.42067210141056
sim_true_wheel_angular_velo:
- 8.249215566672863
- 8.326019114966307
sim_gnss_error_en:
- -0.4091129354964216
- -0.5899633321710258
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 1.0
sim_perturbation: ''
