ublox_latitude: 34.6946778
ublox_longitude: 137.4205305
wit_EKF_rpy:
- 0.18393675174848523
- -0.00938606891085813
- -165.31896892030133
whill_local_position_xyz:
- 38.862819384688876
- 7.062138454361568
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4791817558247806
whill_steering: 0.07
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.25925925925926
sim_time: 41.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0029785285764237814
- -0.0014618157149558753
- 0.004192044975843609
wit_linear_acceleration_xyz:
- 0.023824320356070537
- 0.03516994703147076
- 9.779705270910162
wit_magnetic_field_xyz:
- -23.50108363817849
- -4.492038846064556
- -31.513696229519706
sim_true_position_xy:
- 48.529691036101205
- -34.93922379463631
sim_true_heading: -2.9121564258719497
sim_true_latitude: 34.69468504662978
sim_true_longitude: 137.42052965005377
sim_true_wheel_angular_velo:
- 8.294396825355411
- 8.310443370506798
sim_gnss_error_en:
- 0.07941278733006293
- -0.7996702313554854
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 1.0
sim_perturbation: ''
