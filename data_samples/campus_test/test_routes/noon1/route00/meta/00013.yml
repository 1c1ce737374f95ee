ublox_latitude: 34.6957725
ublox_longitude: 137.4186153
wit_EKF_rpy:
- 0.3456503573557953
- -0.2144616784251803
- 114.8488386314136
whill_local_position_xyz:
- 2.4374223726364685
- 0.01614219981425301
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.015431362695044432
whill_steering: 0.03
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.0888888888888895
- 7.103703703703704
sim_time: 3.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011319665741916197
- -0.0005405773914632691
- 0.003738118771889204
wit_linear_acceleration_xyz:
- 0.025648582517348417
- 0.061557457622529045
- 9.820529031920584
wit_magnetic_field_xyz:
- -0.3543886470663527
- -35.481883773256065
- -32.171623854030834
sim_true_position_xy:
- -128.0734915674411
- 86.81209684426344
sim_true_heading: 1.9942906509329994
sim_true_latitude: 34.695782541140176
sim_true_longitude: 137.41860219536238
sim_true_wheel_angular_velo:
- 7.112416756664156
- 7.118824798079713
sim_gnss_error_en:
- 1.2052668869699883
- -1.1088579130897487
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
