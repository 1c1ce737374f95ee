ublox_latitude: 34.6943144
ublox_longitude: 137.4206605
wit_EKF_rpy:
- -0.2586383226125183
- -0.26665098985775987
- -162.89806929010547
whill_local_position_xyz:
- 39.38483777845987
- 49.67787368216059
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5726349110677427
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.11111111111111
- 8.274074074074074
sim_time: 75.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002877039045628364
- 0.0022428487330026104
- 0.017425866169919098
wit_linear_acceleration_xyz:
- 0.012210198656304367
- -0.02595439090029496
- 9.78585057124912
wit_magnetic_field_xyz:
- -22.991504406838843
- -2.5504265609383334
- -31.2831206742688
sim_true_position_xy:
- 60.843223520948555
- -75.3048636975818
sim_true_heading: -2.8383728017946517
sim_true_latitude: 34.69432117845543
sim_true_longitude: 137.42066403628138
sim_true_wheel_angular_velo:
- 8.15229908395793
- 8.201499634030505
sim_gnss_error_en:
- -0.31966268366286954
- -0.7505247730019665
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
