ublox_latitude: 34.6941097
ublox_longitude: 137.4207237
wit_EKF_rpy:
- 0.026090392460115613
- 0.160028794894906
- 20.377964852557497
whill_local_position_xyz:
- 10.127872239799867
- 12.04839840882731
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.643879602084178
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.177777777777779
sim_time: 20.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002312089216773833
- -0.001328226289352786
- -0.04267543762948563
wit_linear_acceleration_xyz:
- 0.017039823955655595
- -0.04916255770007615
- 9.81176449171906
wit_magnetic_field_xyz:
- 41.44738048816924
- -12.38781831722667
- -31.032782930953946
sim_true_position_xy:
- 64.741231227709
- -98.19162414346155
sim_true_heading: 0.3069876783632033
sim_true_latitude: 34.694114870349225
sim_true_longitude: 137.4207065769575
sim_true_wheel_angular_velo:
- 8.320571390496848
- 8.175185149293249
sim_gnss_error_en:
- 1.5655057182606325
- -0.5746317621768349
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
