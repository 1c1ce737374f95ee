ublox_latitude: 34.6948134
ublox_longitude: 137.4206627
wit_EKF_rpy:
- 0.09179318133181202
- 0.07959727382880372
- -73.57031045569785
whill_local_position_xyz:
- 24.75237639689194
- 88.93516203398997
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05637639801951152
whill_steering: 0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.214814814814815
sim_time: 97.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013383488820593327
- -0.004822361665502896
- 0.015384383565260775
wit_linear_acceleration_xyz:
- -0.046963398984777686
- 0.033757229721669585
- 9.811186917865324
wit_magnetic_field_xyz:
- 15.543444731711396
- 22.48192268177767
- -30.862041027998306
sim_true_position_xy:
- 61.28428075817077
- -20.04653497615137
sim_true_heading: -1.2847110418162146
sim_true_latitude: 34.69481929293064
sim_true_longitude: 137.4206688539391
sim_true_wheel_angular_velo:
- 8.23881675753558
- 8.289157023955463
sim_gnss_error_en:
- -0.5621404826942094
- -0.6554854102884001
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 1.0
sim_perturbation: ''
