ublox_latitude: 34.694267
ublox_longitude: 137.4206764
wit_EKF_rpy:
- -0.308960945972345
- 0.08258788664951115
- -163.86929808441423
whill_local_position_xyz:
- 39.42809226585357
- 54.62899616496562
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.556153101939113
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.362962962962964
sim_time: 79.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0035364493276822326
- 0.000618649593428676
- 0.01664134506745489
wit_linear_acceleration_xyz:
- -0.003034129138750225
- -0.03545139279650501
- 9.813185139879334
wit_magnetic_field_xyz:
- -22.671365973303597
- -3.2630106819976725
- -30.485897342762875
sim_true_position_xy:
- 62.266389990344486
- -80.03257719148678
sim_true_heading: -2.8552543754743662
sim_true_latitude: 34.694278561395876
sim_true_longitude: 137.4206795682161
sim_true_wheel_angular_velo:
- 8.222501978861876
- 8.268404255226246
sim_gnss_error_en:
- -0.2873114015515164
- -1.2773152556904213
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
