ublox_latitude: 34.6944911
ublox_longitude: 137.4205796
wit_EKF_rpy:
- 0.3648857103014816
- 0.32825624914008317
- 15.734752271377571
whill_local_position_xyz:
- 8.010558396750376
- 55.740704615378306
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6008305643851848
whill_steering: 0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 8.222222222222223
sim_time: 56.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0015848771406337414
- -0.0007884531368959435
- 0.0264706769735097
wit_linear_acceleration_xyz:
- -0.011982159005063064
- 0.09360357052457868
- 9.848724299418418
wit_magnetic_field_xyz:
- 41.79666267236502
- -9.850357960062425
- -32.55103776524596
sim_true_position_xy:
- 51.90932864143947
- -56.15553052870436
sim_true_heading: 0.28308989743349766
sim_true_latitude: 34.69449379656069
sim_true_longitude: 137.42056653390682
sim_true_wheel_angular_velo:
- 8.170046806148761
- 8.24544872990356
sim_gnss_error_en:
- 1.1992123442822464
- -0.29444682308407966
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 1.0
sim_perturbation: ''
