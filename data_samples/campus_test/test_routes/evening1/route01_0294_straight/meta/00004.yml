ublox_latitude: 34.6943015
ublox_longitude: 137.4206668
wit_EKF_rpy:
- 0.03938306656161465
- -0.04723317240823951
- -163.54259054757216
whill_local_position_xyz:
- 39.765516951255364
- 51.11597878910794
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5496563488284996
whill_steering: -0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.422222222222222
- 8.185185185185185
sim_time: 74.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001163468209778441
- 0.002114923194085097
- -0.021285203020900794
wit_linear_acceleration_xyz:
- 0.019207811432412264
- -0.019916592263762495
- 9.821625735895912
wit_magnetic_field_xyz:
- -23.2727934713848
- -3.312928446650925
- -31.721242988386432
sim_true_position_xy:
- 61.271034349969064
- -76.60279501356368
sim_true_heading: -2.850750033281402
sim_true_latitude: 34.69430947850244
sim_true_longitude: 137.42066870526787
sim_true_wheel_angular_velo:
- 8.288484318474076
- 8.217030103142744
sim_gnss_error_en:
- -0.17196693018017933
- -0.8903959444339361
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 1.0
sim_perturbation: ''
