ublox_latitude: 34.6946352
ublox_longitude: 137.4205542
wit_EKF_rpy:
- 0.05861682459206571
- 0.25344458810306153
- -164.16238250284792
whill_local_position_xyz:
- 39.33312799792788
- 13.980382793065896
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5258458525612717
whill_steering: 0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.340740740740742
sim_time: 44.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00046556599153551426
- -0.00101698757099549
- 0.018204271635726653
wit_linear_acceleration_xyz:
- -0.010165912451851906
- 0.030007286259795957
- 9.833729945522153
wit_magnetic_field_xyz:
- -23.67580079990249
- -3.8112445999755336
- -29.843610673364733
sim_true_position_xy:
- 50.45821954198056
- -41.34008934189935
sim_true_heading: -2.87240948808956
sim_true_latitude: 34.69462734729042
sim_true_longitude: 137.42055069751268
sim_true_wheel_angular_velo:
- 8.16801501372701
- 8.225411224039151
sim_gnss_error_en:
- 0.31919102030220936
- 0.8729933910721914
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.99
sim_perturbation: ''
