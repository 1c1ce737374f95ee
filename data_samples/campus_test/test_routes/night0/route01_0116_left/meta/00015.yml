ublox_latitude: 34.6947475
ublox_longitude: 137.4205207
wit_EKF_rpy:
- 0.10724942027007138
- 0.24169433829394957
- 144.89515979765355
whill_local_position_xyz:
- 38.050196083593136
- 0.5797957217232927
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.6179518163651597
whill_steering: 0.41
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.155555555555556
- 7.437037037037038
sim_time: 32.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010324427385026433
- -0.00166568511224282
- 0.37080725148980287
wit_linear_acceleration_xyz:
- -0.019247282733557646
- 0.3949933664014328
- 9.830637213765106
wit_magnetic_field_xyz:
- -15.226978024198985
- -27.905823565491133
- -30.8586588631324
sim_true_position_xy:
- 47.56131547879302
- -28.276384218713634
sim_true_heading: 2.501797298467868
sim_true_latitude: 34.694745107430116
sim_true_longitude: 137.42051908163768
sim_true_wheel_angular_velo:
- 6.154407282987346
- 7.339688936617661
sim_gnss_error_en:
- 0.1437454243315474
- 0.2606159595137593
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.41
- 0.81
sim_perturbation: ''
