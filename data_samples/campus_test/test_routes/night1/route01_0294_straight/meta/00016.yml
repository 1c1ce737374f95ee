ublox_latitude: 34.6942674
ublox_longitude: 137.4206794
wit_EKF_rpy:
- -0.09878197411594554
- 0.034121134097417856
- -163.80032815192993
whill_local_position_xyz:
- 39.51078347383535
- 54.50067329410057
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5653879220454943
whill_steering: 0.0
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.051851851851852
- 8.007407407407408
sim_time: 77.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0025284545937022027
- -0.001306067277461338
- -0.0027195437594692987
wit_linear_acceleration_xyz:
- -0.039182462051305496
- -0.01882883678862715
- 9.821767668086535
wit_magnetic_field_xyz:
- -22.189481043110945
- -3.85520871166957
- -30.15336232975426
sim_true_position_xy:
- 62.37377038888617
- -80.23121642194715
sim_true_heading: -2.8412023051859867
sim_true_latitude: 34.69427677079798
sim_true_longitude: 137.42068074013878
sim_true_wheel_angular_velo:
- 8.041660969367419
- 8.039285537527261
sim_gnss_error_en:
- -0.12274155202883949
- -1.040192015072741
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.96
sim_perturbation: ''
