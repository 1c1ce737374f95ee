ublox_latitude: 34.6957744
ublox_longitude: 137.4185791
wit_EKF_rpy:
- -0.09301146549891096
- -0.29946141089912426
- 126.32601911674732
whill_local_position_xyz:
- 4.581570870009877
- 0.0947486525337062
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.21841761142046914
whill_steering: 0.37
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.7555555555555555
- 7.65925925925926
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.000989002572469755
- 0.00244922455941738
- 0.2661561991461999
wit_linear_acceleration_xyz:
- -0.015322708752681852
- 0.27287932630159534
- 9.823507542090342
wit_magnetic_field_xyz:
- -6.925059539932975
- -32.50670290815812
- -32.35587680069668
sim_true_position_xy:
- -129.99768296288593
- 85.89345423733297
sim_true_heading: 2.1978608715980483
sim_true_latitude: 34.695774259989925
sim_true_longitude: 137.41858119472033
sim_true_wheel_angular_velo:
- 6.768062409728312
- 7.635429274263655
sim_gnss_error_en:
- -0.19577793018423853
- 0.016098657807037176
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
