ublox_latitude: 34.6942707
ublox_longitude: 137.4206773
wit_EKF_rpy:
- -0.18181635926534082
- 0.15300940988940165
- -164.04371761646803
whill_local_position_xyz:
- 39.42303697814421
- 54.31892638725189
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5529497780929595
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.348148148148148
sim_time: 79.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003947092661120746
- 0.0016555011039270557
- 0.013804987190000726
wit_linear_acceleration_xyz:
- 0.007151611433794214
- -0.017168050723649797
- 9.803913676936602
wit_magnetic_field_xyz:
- -23.073330040397927
- -3.729727129588392
- -31.106644584648787
sim_true_position_xy:
- 62.17956888851395
- -79.7358549867746
sim_true_heading: -2.858500377592645
sim_true_latitude: 34.69428123614075
sim_true_longitude: 137.42067862068245
sim_true_wheel_angular_velo:
- 8.224829037312988
- 8.261376658308178
sim_gnss_error_en:
- -0.11900193582434318
- -1.1658280137383137
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
