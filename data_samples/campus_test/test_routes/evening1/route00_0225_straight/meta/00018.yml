ublox_latitude: 34.6945078
ublox_longitude: 137.4205572
wit_EKF_rpy:
- -0.01012477378332663
- 0.053571914979040666
- 19.710904996535852
whill_local_position_xyz:
- 7.113852645125363
- 58.38839557437567
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6443974621857769
whill_steering: -0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.074074074074074
sim_time: 60.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017458168119268767
- 0.0029718519467018998
- -0.03187531515850647
wit_linear_acceleration_xyz:
- 0.013033265753945868
- -0.04273159651879595
- 9.827691661245087
wit_magnetic_field_xyz:
- 40.6622214670464
- -12.129115614542691
- -32.80058624137872
sim_true_position_xy:
- 51.046883114452235
- -53.62711064274818
sim_true_heading: 0.3074084089735303
sim_true_latitude: 34.694516588509906
sim_true_longitude: 137.42055712140393
sim_true_wheel_angular_velo:
- 8.197240035105876
- 8.089609897313817
sim_gnss_error_en:
- 0.01153183210309311
- -0.9762573121674215
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.98
sim_perturbation: ''
