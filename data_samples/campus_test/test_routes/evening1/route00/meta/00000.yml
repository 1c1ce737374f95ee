ublox_latitude: 34.6957859
ublox_longitude: 137.4186297
wit_EKF_rpy:
- 0.047264648644640694
- -0.11010672985826706
- 113.82259789423978
whill_local_position_xyz:
- 0.0
- 0.0
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0
whill_steering: 0.0
whill_throttle: 0.2
whill_LR_wheel_angular_velo:
- 0.007407407407407408
- 0.014814814814814815
sim_time: 0.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001728068173821592
- 0.0017688997775760031
- 0.00258971538017329
wit_linear_acceleration_xyz:
- 0.018867275766176212
- 0.008098995967088114
- 9.81787012609078
wit_magnetic_field_xyz:
- -0.22327536743548598
- -36.777842082272684
- -32.545459750849815
sim_true_position_xy:
- -125.8593226965671
- 87.7860595511074
sim_true_heading: 1.977992158698418
sim_true_latitude: 34.69579132099374
sim_true_longitude: 137.4186263608388
sim_true_wheel_angular_velo:
- 0.0
- 0.0
sim_gnss_error_en:
- 0.30914994265113854
- -0.6021488694237926
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
