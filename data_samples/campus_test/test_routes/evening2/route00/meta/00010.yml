ublox_latitude: 34.6957993
ublox_longitude: 137.4186146
wit_EKF_rpy:
- 0.13903722133397872
- 0.21330679905262293
- 113.425545807757
whill_local_position_xyz:
- 1.6300771022036615
- 0.003335157575587689
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.006805300358051854
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.785185185185186
- 6.9185185185185185
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0007323191843374981
- -0.0015354061969869697
- 0.007178924980262929
wit_linear_acceleration_xyz:
- 0.052409934795846415
- 0.03286715467751853
- 9.798442008087294
wit_magnetic_field_xyz:
- -0.45208588249751563
- -36.05103909303386
- -31.816045716827087
sim_true_position_xy:
- -127.33839493774194
- 87.14471064535556
sim_true_heading: 1.9847994071292732
sim_true_latitude: 34.695785539507995
sim_true_longitude: 137.41861021821745
sim_true_wheel_angular_velo:
- 6.863828827910195
- 6.8941901696123
sim_gnss_error_en:
- 0.4054130736668331
- 1.5304580672510824
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
