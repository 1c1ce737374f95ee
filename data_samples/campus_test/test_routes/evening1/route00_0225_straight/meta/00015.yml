ublox_latitude: 34.6945016
ublox_longitude: 137.4205598
wit_EKF_rpy:
- -0.08495943702867825
- -0.10764287296820459
- 20.86075356866514
whill_local_position_xyz:
- 7.1913141175912
- 57.47750541802265
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6650057302666394
whill_steering: -0.04
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.125925925925927
sim_time: 60.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002897389200871363
- 0.001992416888122484
- -0.014781649150930288
wit_linear_acceleration_xyz:
- -0.02597228026051349
- -0.03488299773157806
- 9.832277867123294
wit_magnetic_field_xyz:
- 40.83231747929187
- -12.55260206060576
- -33.08289835980481
sim_true_position_xy:
- 51.334157328912795
- -54.497984070259506
sim_true_heading: 0.32789691968090207
sim_true_latitude: 34.69450873819138
sim_true_longitude: 137.42056025663777
sim_true_wheel_angular_velo:
- 8.22241091618119
- 8.16550872128314
sim_gnss_error_en:
- -0.03967036354483838
- -0.7965880650883898
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.97
sim_perturbation: ''
