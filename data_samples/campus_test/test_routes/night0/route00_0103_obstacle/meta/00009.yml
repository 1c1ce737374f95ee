ublox_latitude: 34.6941903
ublox_longitude: 137.4206743
wit_EKF_rpy:
- -0.2646475245677471
- 0.01620540100596452
- 16.037934286639874
whill_local_position_xyz:
- 9.610943121270617
- 20.93247962427087
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5985404819027396
whill_steering: 0.05
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.096296296296297
- 8.266666666666667
sim_time: 28.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014354675023173558
- 0.0025065813870808066
- 0.0257800808322259
wit_linear_acceleration_xyz:
- -0.013894287475580427
- -0.012931817319062676
- 9.840086890830374
wit_magnetic_field_xyz:
- 41.67117441642717
- -9.311786876373489
- -31.387418808337205
sim_true_position_xy:
- 62.19617796836039
- -89.70824092650412
sim_true_heading: 0.259298847705296
sim_true_latitude: 34.69419134217373
sim_true_longitude: 137.42067880121806
sim_true_wheel_angular_velo:
- 8.12255820753243
- 8.204845729837665
sim_gnss_error_en:
- -0.410320647772416
- -0.11493868319978623
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.98
sim_perturbation: ''
