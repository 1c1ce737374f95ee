ublox_latitude: 34.6939533
ublox_longitude: 137.4206269
wit_EKF_rpy:
- 0.04053655664607192
- -0.08602559201841595
- 103.20249774887887
whill_local_position_xyz:
- 55.11647314116217
- 86.7519274537925
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.07287531465003852
whill_steering: 0.05
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.214814814814815
sim_time: 115.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007709881556027826
- -0.0023476017000756064
- 0.03271963648431515
wit_linear_acceleration_xyz:
- 0.014659781377492123
- 0.046946164893571764
- 9.76387073230996
wit_magnetic_field_xyz:
- 5.613752409880276
- -35.80549316068352
- -32.63511708299053
sim_true_position_xy:
- 57.131401095584685
- -115.42423676268612
sim_true_heading: 1.7989237413347183
sim_true_latitude: 34.69395953105192
sim_true_longitude: 137.42062352314554
sim_true_wheel_angular_velo:
- 8.131505257871588
- 8.238779216212071
sim_gnss_error_en:
- 0.31146499252146176
- -0.6954944198585762
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.97
sim_perturbation: ''
