ublox_latitude: 34.694222
ublox_longitude: 137.4206574
wit_EKF_rpy:
- 0.16885339629455226
- 0.26887291938586055
- 16.23138440866391
whill_local_position_xyz:
- 9.272440694124075
- 25.61552764157592
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6388577217637796
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 7.681481481481482
- 7.5851851851851855
sim_time: 33.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006401440609148789
- -0.0036455931527286513
- 0.0018373537844767215
wit_linear_acceleration_xyz:
- 0.08725974229018624
- 0.02900731797625519
- 9.817989400445427
wit_magnetic_field_xyz:
- 41.577990123761836
- -10.285402882435067
- -32.03146206671222
sim_true_position_xy:
- 60.76669907784987
- -85.18493953360522
sim_true_heading: 0.3016961754340155
sim_true_latitude: 34.69423211660448
sim_true_longitude: 137.42066320039157
sim_true_wheel_angular_velo:
- 7.626441535292421
- 7.629276643044413
sim_gnss_error_en:
- -0.534608713761199
- -1.1229009247054489
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
