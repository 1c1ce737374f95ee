ublox_latitude: 34.6947393
ublox_longitude: 137.4205257
wit_EKF_rpy:
- 0.14400745537883605
- -0.261776897152508
- 136.06330634450356
whill_local_position_xyz:
- 37.23580975812835
- 0.24913806737867453
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.4573001864404851
whill_steering: 0.39
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.02962962962963
- 7.0814814814814815
sim_time: 34.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004898086897281852
- -0.0023787431521018806
- 0.3418130534044951
wit_linear_acceleration_xyz:
- 0.00015168964458379432
- 0.35954803347337283
- 9.760771265972016
wit_magnetic_field_xyz:
- -10.524937137721146
- -30.560945571794267
- -32.28184664061067
sim_true_position_xy:
- 47.927229919962286
- -27.937785033958413
sim_true_heading: 2.348162138110533
sim_true_latitude: 34.694748159643595
sim_true_longitude: 137.42052307522738
sim_true_wheel_angular_velo:
- 6.048055410095034
- 7.146057918964343
sim_gnss_error_en:
- 0.2373595489445171
- -0.98747920853688
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.39
- 0.79
sim_perturbation: ''
