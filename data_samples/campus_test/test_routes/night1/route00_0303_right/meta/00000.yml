ublox_latitude: 34.6946944
ublox_longitude: 137.4204822
wit_EKF_rpy:
- 0.011344866013200262
- -0.0418352461996901
- 15.232781182800649
whill_local_position_xyz:
- 6.244226386497842
- 80.08933339175641
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6062158933181372
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.22962962962963
- 8.222222222222223
sim_time: 75.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011223235771610888
- 0.00039604647026979527
- -0.013815074029344239
wit_linear_acceleration_xyz:
- 0.007181364683634037
- -0.0140509105443593
- 9.835290662917767
wit_magnetic_field_xyz:
- 41.233697245648834
- -10.29676056994492
- -32.709357048270434
sim_true_position_xy:
- 44.77260144031718
- -33.12677721497827
sim_true_heading: 0.27970513328027913
sim_true_latitude: 34.6947013847166
sim_true_longitude: 137.42048864550577
sim_true_wheel_angular_velo:
- 8.238457625482013
- 8.198578291387339
sim_gnss_error_en:
- -0.5882769675679246
- -0.7732401992521758
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
