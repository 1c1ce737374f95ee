ublox_latitude: 34.6942943
ublox_longitude: 137.4206684
wit_EKF_rpy:
- -0.354883504006347
- -0.02299111826750773
- -163.41759844579934
whill_local_position_xyz:
- 39.378596821401814
- 51.84512610213094
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5636523795055002
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.325925925925926
sim_time: 77.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0022522313084775733
- 0.0016099355041572293
- -0.017615432107426093
wit_linear_acceleration_xyz:
- -0.0071807813127976565
- -0.0857768422786914
- 9.794520440498703
wit_magnetic_field_xyz:
- -22.529716781639845
- -3.270591524560649
- -31.52078172581316
sim_true_position_xy:
- 61.49036276780547
- -77.36656225270487
sim_true_heading: -2.8475386460209156
sim_true_latitude: 34.69430259367096
sim_true_longitude: 137.42067109893827
sim_true_wheel_angular_velo:
- 8.29514767046792
- 8.233232723080572
sim_gnss_error_en:
- -0.25076819975344383
- -0.9174997801983873
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
