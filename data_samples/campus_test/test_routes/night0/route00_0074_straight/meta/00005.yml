ublox_latitude: 34.6941077
ublox_longitude: 137.4207126
wit_EKF_rpy:
- -0.06379587785172612
- 0.11698892108976353
- 20.734529030645565
whill_local_position_xyz:
- 10.25875146212102
- 10.78824222668206
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.684357850607386
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.311111111111112
sim_time: 19.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006652885132444728
- 0.003250516727453103
- 0.013711704644473474
wit_linear_acceleration_xyz:
- -0.009007055302496255
- 0.007359445389872155
- 9.852930515808808
wit_magnetic_field_xyz:
- 40.86905964180579
- -11.749442000011383
- -31.308550315717085
sim_true_position_xy:
- 65.15059260092572
- -99.41102957986212
sim_true_heading: 0.3454562038183444
sim_true_latitude: 34.694103878250345
sim_true_longitude: 137.42071104457762
sim_true_wheel_angular_velo:
- 8.214097874184072
- 8.250212830553025
sim_gnss_error_en:
- 0.1402307683431274
- 0.42536505951817827
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
