ublox_latitude: 34.6948549
ublox_longitude: 137.4207963
wit_EKF_rpy:
- 0.16137032973592774
- -0.35478711150627523
- -71.19336158035982
whill_local_position_xyz:
- 36.66144617470827
- 89.22460209219516
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08847843619254013
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 0.4
- 0.43703703703703706
sim_time: 107.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005731620669932437
- -0.0015710252684993432
- -0.002830590919117258
wit_linear_acceleration_xyz:
- -0.09473019727279815
- 0.02768279343169954
- 9.822729854210484
wit_magnetic_field_xyz:
- 16.705713933128248
- 22.309945873757666
- -30.79630693078047
sim_true_position_xy:
- 72.56317416916781
- -16.419317593652984
sim_true_heading: -1.243264407998702
sim_true_latitude: 34.69485198897438
sim_true_longitude: 137.42079195159613
sim_true_wheel_angular_velo:
- 0.4341665156948717
- 0.4367914017546945
sim_gnss_error_en:
- 0.40198341381315134
- 0.32556214530852584
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
