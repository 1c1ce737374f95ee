ublox_latitude: 34.6941383
ublox_longitude: 137.4206997
wit_EKF_rpy:
- 0.03350708669689785
- 0.0906199425289569
- 16.485608207171133
whill_local_position_xyz:
- 9.917143350602572
- 14.876479686038861
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6101692862843373
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.281481481481482
sim_time: 23.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014167807634431003
- -0.00021765659394470645
- 0.006665867441115901
wit_linear_acceleration_xyz:
- 0.017812897919174852
- 0.013595339559802841
- 9.813011651329317
wit_magnetic_field_xyz:
- 40.926503444716246
- -10.128801364592945
- -31.724438759391433
sim_true_position_xy:
- 63.918839283838345
- -95.45814071543518
sim_true_heading: 0.26994093297558663
sim_true_latitude: 34.69413951081019
sim_true_longitude: 137.4206976016908
sim_true_wheel_angular_velo:
- 8.25659597118119
- 8.268792372044878
sim_gnss_error_en:
- 0.1906695218720513
- -0.13833127238315443
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
