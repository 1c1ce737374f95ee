ublox_latitude: 34.6941437
ublox_longitude: 137.4206962
wit_EKF_rpy:
- -0.2122452091056866
- 0.2541658072752809
- 17.29806234777942
whill_local_position_xyz:
- 9.965322620167687
- 15.13950933297096
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.622406364468615
whill_steering: 0.05
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.222222222222223
- 8.42962962962963
sim_time: 23.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012482454422674885
- 0.003362899285909947
- 0.03408369477223847
wit_linear_acceleration_xyz:
- -0.032536941031283115
- 0.007243957965294192
- 9.839307795157186
wit_magnetic_field_xyz:
- 41.385222231052104
- -10.463921101147315
- -31.25623703988671
sim_true_position_xy:
- 63.86831236976967
- -95.25298349140506
sim_true_heading: 0.2834172889459743
sim_true_latitude: 34.69414136015982
sim_true_longitude: 137.42069705026233
sim_true_wheel_angular_velo:
- 8.244468893442217
- 8.358124729130472
sim_gnss_error_en:
- -0.0823626154312383
- 0.2650879818737899
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.97
sim_perturbation: ''
