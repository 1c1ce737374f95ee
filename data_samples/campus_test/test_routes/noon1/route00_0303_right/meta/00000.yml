ublox_latitude: 34.6947006
ublox_longitude: 137.4205101
wit_EKF_rpy:
- 0.30866414104564904
- 0.12281982935751169
- 17.72639691901544
whill_local_position_xyz:
- 6.996720341017979
- 79.45043468998696
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6293535091003901
whill_steering: -0.02
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.22962962962963
- 8.274074074074074
sim_time: 75.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00018097853109124893
- -0.001151021344301378
- 0.01597732751692784
wit_linear_acceleration_xyz:
- 0.012215944224012459
- 0.07116627663459746
- 9.851160566342356
wit_magnetic_field_xyz:
- 41.08207614815601
- -10.997836152110297
- -32.33170463720209
sim_true_position_xy:
- 44.88423374124275
- -33.404530894520235
sim_true_heading: 0.31866491598337676
sim_true_latitude: 34.694698880960054
sim_true_longitude: 137.4204898638393
sim_true_wheel_angular_velo:
- 8.256521194404025
- 8.302189685892836
sim_gnss_error_en:
- 1.8538213984410616
- 0.19160340749087873
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 1.0
sim_perturbation: ''
