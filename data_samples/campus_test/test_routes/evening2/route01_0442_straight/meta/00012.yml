ublox_latitude: 34.6939678
ublox_longitude: 137.4206349
wit_EKF_rpy:
- 0.07014922354943592
- 0.3201341244219341
- 102.76919844356122
whill_local_position_xyz:
- 53.16283970658588
- 87.41532042077841
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.08513474931588999
whill_steering: 0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.311111111111112
- 8.296296296296296
sim_time: 113.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002415214117017076
- 0.0007310988156259113
- 0.022164108086285543
wit_linear_acceleration_xyz:
- -0.02137681899520583
- 0.039473380044632134
- 9.791601757033149
wit_magnetic_field_xyz:
- 6.904239773194399
- -35.629040576593134
- -31.66052686334289
sim_true_position_xy:
- 58.29590602747366
- -115.14522798782967
sim_true_heading: 1.777328079944306
sim_true_latitude: 34.693962046052
sim_true_longitude: 137.4206362323888
sim_true_wheel_angular_velo:
- 8.22282971421876
- 8.29861386664154
sim_gnss_error_en:
- -0.12260829375236426
- 0.6333375111960514
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.99
sim_perturbation: ''
