ublox_latitude: 34.6940781
ublox_longitude: 137.4207295
wit_EKF_rpy:
- 0.016914482336809755
- -0.06539997385080916
- 20.685364095420177
whill_local_position_xyz:
- 10.398955158166233
- 9.279915834702047
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6522406267053653
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.162962962962963
- 8.362962962962964
sim_time: 18.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002202281384519821
- -0.0016873878326480003
- 0.0615293547413669
wit_linear_acceleration_xyz:
- 9.236627316660747e-05
- 0.07855940983091679
- 9.81516697087038
wit_magnetic_field_xyz:
- 41.286568588098056
- -12.345793191698256
- -31.639917184504963
sim_true_position_xy:
- 65.64593190430158
- -100.82252087401363
sim_true_heading: 0.3146498302581149
sim_true_latitude: 34.69409115462835
sim_true_longitude: 137.42071645053272
sim_true_wheel_angular_velo:
- 8.165354521427615
- 8.352436803451159
sim_gnss_error_en:
- 1.1989498475149727
- -1.4433348164428441
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
