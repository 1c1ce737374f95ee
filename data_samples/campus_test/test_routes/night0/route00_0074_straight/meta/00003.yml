ublox_latitude: 34.6940987
ublox_longitude: 137.4207118
wit_EKF_rpy:
- -0.1375668878101829
- 0.004994139300853051
- 19.967737772457436
whill_local_position_xyz:
- 10.325471996158475
- 10.173942890026707
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6710972359865222
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.103703703703705
- 8.355555555555556
sim_time: 19.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0003040362682306954
- 0.0031947390578128893
- 0.04361505814817457
wit_linear_acceleration_xyz:
- -0.0008584461707782497
- 0.031584696827689294
- 9.848584043417228
wit_magnetic_field_xyz:
- 40.953886552430816
- -11.641221209582143
- -31.35443787346342
sim_true_position_xy:
- 65.35630836237314
- -99.99236049499149
sim_true_heading: 0.3322376257711661
sim_true_latitude: 34.6940986379524
sim_true_longitude: 137.4207132896861
sim_true_wheel_angular_velo:
- 8.142299543041602
- 8.275580248995503
sim_gnss_error_en:
- -0.14071402862094912
- 0.006571339588336569
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
