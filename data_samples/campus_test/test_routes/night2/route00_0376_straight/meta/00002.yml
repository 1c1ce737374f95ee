ublox_latitude: 34.6948018
ublox_longitude: 137.4206264
wit_EKF_rpy:
- 0.11189413475617857
- 0.2850244573891412
- -70.03225304003475
whill_local_position_xyz:
- 21.059835783240956
- 88.61112168601527
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.12047683992520616
whill_steering: -0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.162962962962963
- 8.11111111111111
sim_time: 94.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007143665584351662
- -0.0030315322288773827
- 0.019078850402022795
wit_linear_acceleration_xyz:
- -0.026528932214599964
- 0.04138414162124155
- 9.799885432441108
wit_magnetic_field_xyz:
- 17.195840581552005
- 23.115032117441757
- -31.352004948670828
sim_true_position_xy:
- 57.76339421727007
- -21.203168705564735
sim_true_heading: -1.2204699399733843
sim_true_latitude: 34.694808866906094
sim_true_longitude: 137.42063042705945
sim_true_wheel_angular_velo:
- 8.11020277258135
- 8.164590495839468
sim_gnss_error_en:
- -0.3691022770730102
- -0.7859248766986677
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.98
sim_perturbation: ''
