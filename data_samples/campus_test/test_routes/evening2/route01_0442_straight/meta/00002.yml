ublox_latitude: 34.693978
ublox_longitude: 137.4206664
wit_EKF_rpy:
- 0.18062240287536405
- -0.14434298447345975
- 107.04812207776509
whill_local_position_xyz:
- 50.05643994155262
- 87.62960409801329
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.01649467108524763
whill_steering: -0.06
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.362962962962964
- 8.133333333333333
sim_time: 111.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0019480977339361271
- 0.0009703971232697041
- -0.0534029839642475
wit_linear_acceleration_xyz:
- -0.0197933626130962
- -0.03513127045445566
- 9.784978108260459
wit_magnetic_field_xyz:
- 5.014803767446549
- -35.34388493231796
- -32.15066824626684
sim_true_position_xy:
- 61.31774381425081
- -114.46077394578421
sim_true_heading: 1.8458344521827854
sim_true_latitude: 34.69396821574198
sim_true_longitude: 137.42066921230287
sim_true_wheel_angular_velo:
- 8.302002146720868
- 8.13241898053842
sim_gnss_error_en:
- -0.2622652162563202
- 1.0865969102586044
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.06
- 0.99
sim_perturbation: ''
