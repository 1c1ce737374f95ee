ublox_latitude: 34.6948345
ublox_longitude: 137.4207107
wit_EKF_rpy:
- 0.12102494543318804
- 0.19205860635968888
- -74.02278726369897
whill_local_position_xyz:
- 26.721755980816013
- 89.66043891567799
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09759434550531185
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 8.185185185185185
sim_time: 98.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00048145012096334244
- -0.0034063406928851623
- -0.0033856997619643213
wit_linear_acceleration_xyz:
- 0.0005302555073849816
- 0.017944483915873978
- 9.785901906643277
wit_magnetic_field_xyz:
- 14.759193946053571
- 23.15940873297332
- -31.501317160821518
sim_true_position_xy:
- 63.81833284372825
- -19.218181157906113
sim_true_heading: -1.2692080358746292
sim_true_latitude: 34.694826759795475
sim_true_longitude: 137.4206965105344
sim_true_wheel_angular_velo:
- 8.149856358015832
- 8.144180592747299
sim_gnss_error_en:
- 1.2971179619598137
- 0.855523222624721
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
