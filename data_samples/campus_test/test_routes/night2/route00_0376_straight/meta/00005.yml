ublox_latitude: 34.6948057
ublox_longitude: 137.4206347
wit_EKF_rpy:
- 0.01697738422073347
- 0.27318787673601846
- -70.15554679091622
whill_local_position_xyz:
- 21.972294136970085
- 88.72264951944118
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11754059674908246
whill_steering: -0.07
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.303703703703704
- 8.11111111111111
sim_time: 95.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00015053892754624963
- -0.0012856237558237962
- -0.021080315924923723
wit_linear_acceleration_xyz:
- -0.013424268947071888
- -0.024069807151666886
- 9.806411922608866
wit_magnetic_field_xyz:
- 17.300082534748952
- 23.15326395249774
- -31.596363631305696
sim_true_position_xy:
- 58.62607850721647
- -20.886760159576813
sim_true_heading: -1.2233026111338008
sim_true_latitude: 34.69481171905475
sim_true_longitude: 137.4206398423786
sim_true_wheel_angular_velo:
- 8.2439831598646
- 8.166811795978274
sim_gnss_error_en:
- -0.47514503816047904
- -0.6659661298290924
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.07
- 0.99
sim_perturbation: ''
