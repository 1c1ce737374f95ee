ublox_latitude: 34.6944911
ublox_longitude: 137.4205595
wit_EKF_rpy:
- 0.09821808139956441
- 0.21364073335815803
- 17.670955580082772
whill_local_position_xyz:
- 7.55431336509448
- 57.17535896113731
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.654815271141912
whill_steering: -0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.318518518518518
sim_time: 57.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006010243805001664
- 0.0014275375369542339
- 0.00766621239890815
wit_linear_acceleration_xyz:
- 0.007674976538587719
- 0.027246910614455562
- 9.861052402303661
wit_magnetic_field_xyz:
- 41.647969157598006
- -10.851067188513158
- -32.629946602740695
sim_true_position_xy:
- 51.54180694634366
- -55.02352809377623
sim_true_heading: 0.32483768636124744
sim_true_latitude: 34.6945040007756
sim_true_longitude: 137.42056252287603
sim_true_wheel_angular_velo:
- 8.255151752747336
- 8.281232135554168
sim_gnss_error_en:
- -0.2760302754054671
- -1.4304905576274485
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 1.0
sim_perturbation: ''
