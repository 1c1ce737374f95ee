ublox_latitude: 34.6939683
ublox_longitude: 137.4206264
wit_EKF_rpy:
- 0.20050350751318005
- 0.5614243899368989
- 104.10425244410808
whill_local_position_xyz:
- 54.09548572470321
- 87.3466678027225
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.06001034348030576
whill_steering: 0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.348148148148148
- 8.362962962962964
sim_time: 114.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004912237666878636
- 0.001780516703673889
- 0.03869335064421102
wit_linear_acceleration_xyz:
- -0.029164482279711725
- 0.08253872149036447
- 9.779609025034729
wit_magnetic_field_xyz:
- 5.613582269377937
- -34.67230755872144
- -32.43395659389668
sim_true_position_xy:
- 57.38717609789017
- -115.3467101050571
sim_true_heading: 1.8024095088604586
sim_true_latitude: 34.69396022988531
sim_true_longitude: 137.42062631463898
sim_true_wheel_angular_velo:
- 8.235847061245265
- 8.364530259448557
sim_gnss_error_en:
- 0.01144302895924909
- 0.89842465439847
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 1.0
sim_perturbation: ''
