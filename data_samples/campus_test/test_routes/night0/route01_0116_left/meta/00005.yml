ublox_latitude: 34.6947635
ublox_longitude: 137.4205458
wit_EKF_rpy:
- 0.2093283001799153
- -0.0050950901213637585
- 111.20687785835166
whill_local_position_xyz:
- 35.63302142506862
- -0.05666773340346173
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.02918315509808208
whill_steering: 0.16
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.614814814814815
- 6.911111111111111
sim_time: 30.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009561811696559832
- 0.000103365287340649
- 0.07066641211949451
wit_linear_acceleration_xyz:
- 0.011984889666909696
- 0.1062251980245509
- 9.825829971734358
wit_magnetic_field_xyz:
- 0.9554313041126836
- -35.832902664128916
- -32.050961641315595
sim_true_position_xy:
- 49.65209896556271
- -26.93386388449455
sim_true_heading: 1.9134129674723201
sim_true_latitude: 34.69475720919566
sim_true_longitude: 137.420541900415
sim_true_wheel_angular_velo:
- 6.6090576114969695
- 6.839055697103552
sim_gnss_error_en:
- 0.3592824247836347
- 0.6969540141784482
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.16
- 0.81
sim_perturbation: ''
