ublox_latitude: 34.6944695
ublox_longitude: 137.4205812
wit_EKF_rpy:
- -0.10457717965876309
- 0.07527125979062825
- 18.395757113711337
whill_local_position_xyz:
- 7.504109948235438
- 53.499513193063486
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6213242454212955
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.207407407407407
sim_time: 56.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001015808626882325
- 0.003025125537299448
- 0.009989831856657898
wit_linear_acceleration_xyz:
- -0.0017794823844669025
- -0.007730415925539642
- 9.812177312009261
wit_magnetic_field_xyz:
- 41.328025430405
- -11.214285155198281
- -32.63190572901296
sim_true_position_xy:
- 52.56441119168868
- -58.30739332390883
sim_true_heading: 0.2845581819466392
sim_true_latitude: 34.694474399015526
sim_true_longitude: 137.4205736832871
sim_true_wheel_angular_velo:
- 8.22119518443102
- 8.248766257449045
sim_gnss_error_en:
- 0.6920297950731611
- -0.5393185495526782
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
