ublox_latitude: 34.6944661
ublox_longitude: 137.4205793
wit_EKF_rpy:
- -0.07776335226690503
- -0.043143533299331696
- 18.32413049104052
whill_local_position_xyz:
- 7.5193926846456085
- 53.19225416846819
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6198850415005313
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.207407407407407
sim_time: 56.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002429322072675528
- 0.0021849940477538885
- 0.004378257597471605
wit_linear_acceleration_xyz:
- 0.029607901686611923
- -0.01002504086533584
- 9.808371268043654
wit_magnetic_field_xyz:
- 40.79122268124709
- -10.955165508672353
- -32.628429623122734
sim_true_position_xy:
- 52.65081306424792
- -58.603730551188626
sim_true_heading: 0.28308880613154663
sim_true_latitude: 34.69447172774186
sim_true_longitude: 137.42057462625098
sim_true_wheel_angular_velo:
- 8.222846765027281
- 8.231587842392466
sim_gnss_error_en:
- 0.42461768614165757
- -0.6254264286740566
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
