ublox_latitude: 34.6939639
ublox_longitude: 137.4206479
wit_EKF_rpy:
- -0.05637019191797354
- -0.05397002490501615
- 102.01694872569735
whill_local_position_xyz:
- 53.583461499414064
- 86.88833964282732
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.09679770003784825
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.244444444444445
- 8.185185185185185
sim_time: 114.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00012029576423734287
- -0.0036739583778801163
- -0.0022163867513170276
wit_linear_acceleration_xyz:
- 0.020326564650596998
- -0.012402796697580326
- 9.783322934077331
wit_magnetic_field_xyz:
- 6.629705479745394
- -35.954410727369144
- -32.72058895005876
sim_true_position_xy:
- 58.63400314557714
- -115.10039119386839
sim_true_heading: 1.7750451373539384
sim_true_latitude: 34.6939624502045
sim_true_longitude: 137.4206399223309
sim_true_wheel_angular_velo:
- 8.218620396346743
- 8.213246909251385
sim_gnss_error_en:
- 0.7290545890979695
- 0.16496511108360726
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
