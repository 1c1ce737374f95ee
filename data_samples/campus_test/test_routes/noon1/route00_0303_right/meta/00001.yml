ublox_latitude: 34.6947051
ublox_longitude: 137.4205099
wit_EKF_rpy:
- 0.21780290731691265
- 0.1619371889680365
- 17.843116197419867
whill_local_position_xyz:
- 6.978205151629139
- 79.75968643082744
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6313495819703425
whill_steering: -0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.274074074074074
sim_time: 76.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002456438101019187
- 7.203429661417203e-05
- 0.0051935578695187735
wit_linear_acceleration_xyz:
- -0.005615306025175142
- 0.04220356292981773
- 9.84923302562084
wit_magnetic_field_xyz:
- 41.834847689180535
- -10.542886698518334
- -32.26450301779245
sim_true_position_xy:
- 44.78647859607347
- -33.10945758799624
sim_true_heading: 0.32067189711711386
sim_true_latitude: 34.6947015408401
sim_true_longitude: 137.42048879696108
sim_true_wheel_angular_velo:
- 8.293599950292117
- 8.301897875734333
sim_gnss_error_en:
- 1.9294175682394648
- 0.3987547440872651
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 1.0
sim_perturbation: ''
