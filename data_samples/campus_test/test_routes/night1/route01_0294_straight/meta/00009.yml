ublox_latitude: 34.6942807
ublox_longitude: 137.4206698
wit_EKF_rpy:
- -0.046704969360346967
- -0.0719248587101509
- -164.22386914596146
whill_local_position_xyz:
- 39.493431866234296
- 52.35361183449761
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.558009861078051
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.25925925925926
sim_time: 75.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00291705309078461
- -0.0002615526440137521
- 0.0011605735125000377
wit_linear_acceleration_xyz:
- -0.009871171865039562
- -0.005195654739822915
- 9.83891333088637
wit_magnetic_field_xyz:
- -23.248786132380587
- -3.1860617184252775
- -30.961303705276634
sim_true_position_xy:
- 61.74282127501552
- -78.17567437364086
sim_true_heading: -2.848382747738643
sim_true_latitude: 34.69429530008558
sim_true_longitude: 137.42067385418306
sim_true_wheel_angular_velo:
- 8.281178027477289
- 8.29043162258462
sim_gnss_error_en:
- -0.3716900789447801
- -1.6186526030167254
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
