ublox_latitude: 34.6941211
ublox_longitude: 137.4207124
wit_EKF_rpy:
- 0.08590664941728131
- 0.39938744061013437
- 18.01758772323203
whill_local_position_xyz:
- 10.052644862411514
- 13.592889750158925
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.601344141848854
whill_steering: 0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.244444444444445
sim_time: 22.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0011710055657865196
- -0.0008720232143254933
- -0.016081717344304705
wit_linear_acceleration_xyz:
- -0.0019048313595750473
- -0.006076635534262938
- 9.837037878801706
wit_magnetic_field_xyz:
- 41.577269470778006
- -10.654626074758776
- -31.124812840836807
sim_true_position_xy:
- 64.3099642731207
- -96.70638483351665
sim_true_heading: 0.2645489808118109
sim_true_latitude: 34.69412825875262
sim_true_longitude: 137.42070187028185
sim_true_wheel_angular_velo:
- 8.275925741028853
- 8.223545886766018
sim_gnss_error_en:
- 0.96402630863751
- -0.7917540077095506
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 1.0
sim_perturbation: ''
