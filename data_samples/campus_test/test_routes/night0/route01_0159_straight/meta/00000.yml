ublox_latitude: 34.6946847
ublox_longitude: 137.4205322
wit_EKF_rpy:
- 0.15366460216015618
- 0.009159729441890646
- -164.62654191153075
whill_local_position_xyz:
- 39.27846517449921
- 8.082706114751458
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5100613761220876
whill_steering: 0.09
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.511111111111111
sim_time: 39.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005800232842248704
- -0.0003024424295964193
- 0.06537108883259503
wit_linear_acceleration_xyz:
- -0.01267831507315896
- 0.10579685594946844
- 9.803111492266332
wit_magnetic_field_xyz:
- -23.829588355643462
- -4.270877001005248
- -30.49203136643205
sim_true_position_xy:
- 48.69849296220946
- -35.74423591197916
sim_true_heading: -2.8884552552851614
sim_true_latitude: 34.69467779001066
sim_true_longitude: 137.42053149230117
sim_true_wheel_angular_velo:
- 8.202945765849666
- 8.412586067871697
sim_gnss_error_en:
- 0.06295791347175628
- 0.7647076685151781
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.09
- 1.0
sim_perturbation: ''
