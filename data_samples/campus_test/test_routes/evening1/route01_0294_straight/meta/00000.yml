ublox_latitude: 34.6943158
ublox_longitude: 137.4206631
wit_EKF_rpy:
- -0.022549560766397622
- 0.249810252579841
- -162.21605164992127
whill_local_position_xyz:
- 39.753934243501405
- 49.87050691659744
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5729130114565892
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.444444444444445
- 8.192592592592593
sim_time: 73.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0001410212391463575
- 0.0033944411831536305
- -0.018923540179555248
wit_linear_acceleration_xyz:
- -0.020728508634968928
- -0.0276641694304551
- 9.850996087915657
wit_magnetic_field_xyz:
- -22.696219967199635
- -2.560213824174507
- -30.893277027120945
sim_true_position_xy:
- 60.90192831660361
- -75.42053723663349
sim_true_heading: -2.8275536285815495
sim_true_latitude: 34.69432013573728
sim_true_longitude: 137.42066467697077
sim_true_wheel_angular_velo:
- 8.29551554539078
- 8.233680504993561
sim_gnss_error_en:
- -0.14183553539661192
- -0.48088698899934507
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
