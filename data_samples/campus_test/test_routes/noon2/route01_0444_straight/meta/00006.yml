ublox_latitude: 34.6939661
ublox_longitude: 137.4206682
wit_EKF_rpy:
- 0.1616910314873676
- -0.031041910069528375
- 105.62415094231135
whill_local_position_xyz:
- 51.41655168435049
- 87.05576454970873
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.03767747000467271
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.451851851851853
- 8.200000000000001
sim_time: 112.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004709016551850022
- -0.0013261078495282797
- -0.05815943337810995
wit_linear_acceleration_xyz:
- 0.027515046185785284
- -0.04498579385272749
- 9.769219642531514
wit_magnetic_field_xyz:
- 5.006701133769159
- -36.19799312656644
- -31.989649713123473
sim_true_position_xy:
- 60.750230007550215
- -114.61838476525237
sim_true_heading: 1.8342434300217771
sim_true_latitude: 34.69396679502635
sim_true_longitude: 137.42066301853424
sim_true_wheel_angular_velo:
- 8.401826691727877
- 8.214062310404033
sim_gnss_error_en:
- 0.47873763704120403
- -0.07535995322711672
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
