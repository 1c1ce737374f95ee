ublox_latitude: 34.6946856
ublox_longitude: 137.420539
wit_EKF_rpy:
- 0.06313749921096537
- -0.06482791053042337
- -165.03913590279137
whill_local_position_xyz:
- 38.91161230393014
- 6.707909927515114
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5183626640899788
whill_steering: -0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 7.903703703703704
sim_time: 38.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001729478851818034
- -0.0021121545677166773
- -0.05712943910138118
wit_linear_acceleration_xyz:
- -8.276987876182319e-06
- -0.05506998731081141
- 9.812824028821789
wit_magnetic_field_xyz:
- -22.88583117614282
- -4.120393960634329
- -31.27726563662737
sim_true_position_xy:
- 48.38052822931257
- -34.33756080166153
sim_true_heading: -2.884394703290681
sim_true_latitude: 34.69469047020037
sim_true_longitude: 137.42052802213453
sim_true_wheel_angular_velo:
- 8.11675379499241
- 7.9447378197105225
sim_gnss_error_en:
- 1.007159556090813
- -0.5454561209550796
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.97
sim_perturbation: ''
