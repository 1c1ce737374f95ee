ublox_latitude: 34.6945099
ublox_longitude: 137.4205596
wit_EKF_rpy:
- -0.13563277083063655
- 0.12064545717506706
- 19.23414638953539
whill_local_position_xyz:
- 7.092716915957754
- 58.69224386633706
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.636141069868537
whill_steering: -0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.066666666666666
sim_time: 61.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0025160125758998233
- 0.0026475320998515244
- -0.030895871892557464
wit_linear_acceleration_xyz:
- 0.012706116633307526
- -0.06301491632185924
- 9.796037327454941
wit_magnetic_field_xyz:
- 41.17163050199523
- -11.561479721447522
- -32.16323715846352
sim_true_position_xy:
- 50.955639729603476
- -53.33551656447808
sim_true_heading: 0.2991653317688985
sim_true_latitude: 34.69451921702754
sim_true_longitude: 137.42055612559886
sim_true_wheel_angular_velo:
- 8.203178323094262
- 8.099511263726907
sim_gnss_error_en:
- 0.3222511843404742
- -1.0322951321029152
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.98
sim_perturbation: ''
