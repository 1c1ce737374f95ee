ublox_latitude: 34.6946898
ublox_longitude: 137.4204918
wit_EKF_rpy:
- -0.08499684221710481
- -0.05013210458092547
- 19.177923878551677
whill_local_position_xyz:
- 5.777899854860488
- 79.96038865922156
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6436655964317448
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.222222222222223
sim_time: 78.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0032177316780309024
- 0.0025742421745117362
- -0.0009353167881556946
wit_linear_acceleration_xyz:
- 0.008577725400196967
- -0.018371771499084515
- 9.803434369216198
wit_magnetic_field_xyz:
- 41.012958123143775
- -11.627516065741965
- -32.99901826892399
sim_true_position_xy:
- 44.75621585315758
- -32.882104804732656
sim_true_heading: 0.3045689693731597
sim_true_latitude: 34.69470359026491
sim_true_longitude: 137.4204884666874
sim_true_wheel_angular_velo:
- 8.275205699769938
- 8.262719239846495
sim_gnss_error_en:
- 0.30977888673205795
- -1.5261979647142272
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
