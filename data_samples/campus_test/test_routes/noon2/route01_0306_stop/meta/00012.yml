ublox_latitude: 34.6942583
ublox_longitude: 137.4206993
wit_EKF_rpy:
- 0.15472479909507894
- 0.1881046905350028
- -161.15009428304933
whill_local_position_xyz:
- 39.53899353199035
- 56.05006658391168
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.570310007394593
whill_steering: 0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 7.948148148148149
- 7.970370370370371
sim_time: 79.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007711326774842719
- -0.003021662379875515
- 0.026951691606174506
wit_linear_acceleration_xyz:
- 0.09010656636082429
- 0.05953515581264232
- 9.782202726903467
wit_magnetic_field_xyz:
- -22.35739741014566
- -2.1709339793321867
- -31.12654490497581
sim_true_position_xy:
- 62.78822019013204
- -81.54626746939464
sim_true_heading: -2.835991557679101
sim_true_latitude: 34.69426491652288
sim_true_longitude: 137.42068526329842
sim_true_wheel_angular_velo:
- 7.890474491894721
- 7.98030840668444
sim_gnss_error_en:
- 1.2871961087848103
- -0.7317850038412441
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 1.0
sim_perturbation: ''
