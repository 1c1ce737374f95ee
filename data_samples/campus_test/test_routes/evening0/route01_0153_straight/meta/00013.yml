ublox_latitude: 34.6946528
ublox_longitude: 137.4205538
wit_EKF_rpy:
- 0.1817163049992409
- 0.05670508515775689
- -160.9517818865216
whill_local_position_xyz:
- 39.066817181985876
- 10.381268602416165
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5892766532441085
whill_steering: 0.0
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.244444444444445
sim_time: 41.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002068774456720976
- -0.002716189698309991
- 0.03527047968550873
wit_linear_acceleration_xyz:
- -0.02083533553047618
- 0.07764166158807739
- 9.825468609555212
wit_magnetic_field_xyz:
- -22.60360142428477
- -2.0752011356534754
- -31.132008412902493
sim_true_position_xy:
- 49.35177752277675
- -37.8825693060094
sim_true_heading: -2.8134078838279852
sim_true_latitude: 34.694658514426145
sim_true_longitude: 137.4205386220831
sim_true_wheel_angular_velo:
- 8.155515172230347
- 8.27156949314739
sim_gnss_error_en:
- 1.3876820357466921
- -0.6389372889062762
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.97
sim_perturbation: ''
