ublox_latitude: 34.6957916
ublox_longitude: 137.4186248
wit_EKF_rpy:
- -0.16593126654601692
- -0.05926309504225796
- 113.61747045272115
whill_local_position_xyz:
- 0.14216666653837765
- -1.4871015147523625e-06
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.00010466145203452829
whill_steering: 0.0
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.688888888888889
- 2.718518518518519
sim_time: 0.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.000344257259223628
- 0.003493319143322891
- 0.0014277651596769196
wit_linear_acceleration_xyz:
- 0.5879531541429254
- -0.0280726836759644
- 9.837546748025536
wit_magnetic_field_xyz:
- -0.635918620193326
- -35.9210141117408
- -31.41287613523557
sim_true_position_xy:
- -125.98057704506489
- 87.7337623848765
sim_true_heading: 1.9779921586984184
sim_true_latitude: 34.695790849557184
sim_true_longitude: 137.41862503746654
sim_true_wheel_angular_velo:
- 2.699427274053812
- 2.699427274053812
sim_gnss_error_en:
- -0.021463078489815414
- 0.08353658441473316
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
