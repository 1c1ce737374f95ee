ublox_latitude: 34.6946747
ublox_longitude: 137.4205297
wit_EKF_rpy:
- 0.10152011415078263
- 0.016874687553337826
- -165.06392411038243
whill_local_position_xyz:
- 38.890698265731096
- 7.371133108821184
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4833156105693441
whill_steering: 0.07
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.303703703703704
sim_time: 41.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0053112458382456856
- -0.002488244577822323
- 0.026414577693526828
wit_linear_acceleration_xyz:
- 0.04157001219961266
- 0.04868674671143534
- 9.759740576960938
wit_magnetic_field_xyz:
- -23.404856791241837
- -3.927819534353516
- -31.622656989998838
sim_true_position_xy:
- 48.60104640751946
- -35.242494092191826
sim_true_heading: -2.9079430674135476
sim_true_latitude: 34.69468231286058
sim_true_longitude: 137.42053042880445
sim_true_wheel_angular_velo:
- 8.269499755858615
- 8.356408389231852
sim_gnss_error_en:
- -0.06882557495448222
- -0.8491361723262066
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 1.0
sim_perturbation: ''
