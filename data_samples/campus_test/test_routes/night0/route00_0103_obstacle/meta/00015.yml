ublox_latitude: 34.6942125
ublox_longitude: 137.4206741
wit_EKF_rpy:
- -0.2869059914415923
- 0.20812908874425803
- 19.41837200168314
whill_local_position_xyz:
- 9.508108849045755
- 22.772370500208712
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6578277096406344
whill_steering: 0.0
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.088888888888889
- 8.311111111111112
sim_time: 29.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00045172092165563275
- 0.00304868541133445
- 0.03706106730953148
wit_linear_acceleration_xyz:
- -0.04691344715216497
- -0.0030040949475096355
- 9.855844868790198
wit_magnetic_field_xyz:
- 40.749804359252266
- -11.479585054199875
- -31.179496047828582
sim_true_position_xy:
- 61.675144959964285
- -87.94521725144837
sim_true_heading: 0.31840534919119845
sim_true_latitude: 34.69420723460978
sim_true_longitude: 137.4206731148584
sim_true_wheel_angular_velo:
- 8.128283754054495
- 8.242003268434914
sim_gnss_error_en:
- 0.09324631914774231
- 0.5874598408561411
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.98
sim_perturbation: ''
