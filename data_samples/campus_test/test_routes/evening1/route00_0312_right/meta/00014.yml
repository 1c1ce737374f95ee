ublox_latitude: 34.6947275
ublox_longitude: 137.4204838
wit_EKF_rpy:
- -0.01872406297699446
- 0.0763297317717123
- -8.098068951976426
whill_local_position_xyz:
- 6.067536238712691
- 83.91255545337313
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.168328050455908
whill_steering: -0.25
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.585185185185185
- 7.718518518518519
sim_time: 81.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003151164405087164
- 0.002075794547180927
- -0.26766452718801353
wit_linear_acceleration_xyz:
- -0.013055839995311225
- -0.33315890104375656
- 9.800166067487206
wit_magnetic_field_xyz:
- 40.12726089908898
- 2.675285813402391
- -32.35172672852448
sim_true_position_xy:
- 44.129049908397135
- -28.956706640909385
sim_true_heading: -0.1711355421649441
sim_true_latitude: 34.69473897496169
sim_true_longitude: 137.42048162204037
sim_true_wheel_angular_velo:
- 8.609062859794614
- 7.74700046140771
sim_gnss_error_en:
- 0.2009994032982365
- -1.2696147079532745
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.25
- 0.98
sim_perturbation: ''
