ublox_latitude: 34.6939604
ublox_longitude: 137.4206375
wit_EKF_rpy:
- 0.12577784390225039
- -0.24518873255698867
- 102.43425627869686
whill_local_position_xyz:
- 54.503121226904454
- 86.80154252933752
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.08783223082290287
whill_steering: 0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.207407407407407
- 8.222222222222223
sim_time: 115.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006911613152666029
- -0.003077921743100393
- 0.02395939905859343
wit_linear_acceleration_xyz:
- 0.052931726287749524
- 0.050853008258624856
- 9.772571198363556
wit_magnetic_field_xyz:
- 5.948018997032112
- -36.35421890976067
- -32.48023260096633
sim_true_position_xy:
- 57.73120289116756
- -115.2899175911765
sim_true_heading: 1.7839795064308452
sim_true_latitude: 34.693960741810095
sim_true_longitude: 137.42063006929737
sim_true_wheel_angular_velo:
- 8.169023569756503
- 8.249333447584311
sim_gnss_error_en:
- 0.6802498393283243
- -0.04184028850730365
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.98
sim_perturbation: ''
