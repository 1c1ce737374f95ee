ublox_latitude: 34.6942682
ublox_longitude: 137.4206967
wit_EKF_rpy:
- 0.05397322700536583
- 0.12204120672906957
- -162.80599817276533
whill_local_position_xyz:
- 39.51756455669475
- 54.69184149674422
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5409679435005434
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 5.7629629629629635
- 5.785185185185186
sim_time: 78.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00037926621512916715
- -0.0038849060663356918
- 0.013533938359081833
wit_linear_acceleration_xyz:
- 0.5347451665151387
- 0.021634022815235698
- 9.770020812980633
wit_magnetic_field_xyz:
- -22.576593985823052
- -2.897332755192795
- -31.35337421186086
sim_true_position_xy:
- 62.40223705273694
- -80.25419812761307
sim_true_heading: -2.865362505027378
sim_true_latitude: 34.6942765636325
sim_true_longitude: 137.42068105081898
sim_true_wheel_angular_velo:
- 5.743152631189922
- 5.7896315985037745
sim_gnss_error_en:
- 1.4303840527597445
- -0.9288935840481746
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
