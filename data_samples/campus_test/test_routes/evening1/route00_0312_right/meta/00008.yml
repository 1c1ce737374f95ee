ublox_latitude: 34.6947086
ublox_longitude: 137.4204841
wit_EKF_rpy:
- 0.016670163465020503
- -0.1051559640042951
- 12.694362856600977
whill_local_position_xyz:
- 5.690015984221709
- 82.11977487879284
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.530551916439489
whill_steering: -0.27
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.533333333333333
- 8.014814814814816
sim_time: 80.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0036214989557441365
- 0.004037803358364279
- -0.16116670721681672
wit_linear_acceleration_xyz:
- 0.01797607951322161
- -0.19985974316856228
- 9.79452091024087
wit_magnetic_field_xyz:
- 41.345309185015346
- -7.714249631544275
- -32.524705485181244
sim_true_position_xy:
- 44.173005393786156
- -30.794563343828223
sim_true_heading: 0.19130853434607786
sim_true_latitude: 34.694722407990206
sim_true_longitude: 137.42048210167206
sim_true_wheel_angular_velo:
- 8.569336039859916
- 8.040905233414234
sim_gnss_error_en:
- 0.1840098463359249
- -1.5272557428393927
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.27
- 0.98
sim_perturbation: ''
