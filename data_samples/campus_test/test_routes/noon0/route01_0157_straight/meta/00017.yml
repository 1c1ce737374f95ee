ublox_latitude: 34.6946508
ublox_longitude: 137.420539
wit_EKF_rpy:
- 0.17706844287194518
- -0.14627605077239902
- -159.03973315494727
whill_local_position_xyz:
- 38.974460925417056
- 10.15618262323841
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5886311703683624
whill_steering: -0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.244444444444445
sim_time: 43.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004736608867113187
- -0.0025516616107996203
- 0.00418548919945288
wit_linear_acceleration_xyz:
- -0.008391384649920898
- 0.03393164876855511
- 9.7695997105344
wit_magnetic_field_xyz:
- -22.965607703901885
- -0.6659840782976922
- -31.68028532821615
sim_true_position_xy:
- 49.40510525896592
- -37.92161557789445
sim_true_heading: -2.801698901655447
sim_true_latitude: 34.69465816244922
sim_true_longitude: 137.4205392040962
sim_true_wheel_angular_velo:
- 8.289652848339069
- 8.289925931002449
sim_gnss_error_en:
- -0.01622776066566116
- -0.8176107603917098
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 1.0
sim_perturbation: ''
