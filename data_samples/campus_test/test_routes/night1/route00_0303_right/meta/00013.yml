ublox_latitude: 34.6947284
ublox_longitude: 137.4204758
wit_EKF_rpy:
- 0.06860504008224669
- -0.0031864728951415716
- -7.287122997915416
whill_local_position_xyz:
- 6.5439814560381
- 84.074418864344
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.2128051697591413
whill_steering: -0.28
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.6
- 7.800000000000001
sim_time: 79.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0001513698741767032
- 0.0007551672852941511
- -0.27061189927785767
wit_linear_acceleration_xyz:
- -0.021675456598880486
- -0.320030481119249
- 9.831353079696658
wit_magnetic_field_xyz:
- 41.028596585758656
- 1.7321699122348309
- -32.72623141690649
sim_true_position_xy:
- 44.09963175380013
- -29.192929160020007
sim_true_heading: -0.11291752281697409
sim_true_latitude: 34.69473684558513
sim_true_longitude: 137.42048130095998
sim_true_wheel_angular_velo:
- 8.619137620064725
- 7.753245785155399
sim_gnss_error_en:
- -0.5018671507329219
- -0.9382858156665523
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.28
- 0.98
sim_perturbation: ''
