ublox_latitude: 34.6939556
ublox_longitude: 137.4206191
wit_EKF_rpy:
- 0.0007170927274847886
- -0.2471645140494659
- 104.25943611843931
whill_local_position_xyz:
- 55.72811664300559
- 86.71302463937033
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0537481327062798
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.192592592592593
sim_time: 116.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007381260092016509
- -0.00260135271400068
- 0.03876464428478478
wit_linear_acceleration_xyz:
- 0.031098591189334564
- 0.04737718023005448
- 9.784668336012194
wit_magnetic_field_xyz:
- 5.278853919231857
- -36.0320533450231
- -32.41657436362836
sim_true_position_xy:
- 56.53657012175682
- -115.56814176450008
sim_true_heading: 1.81787866035115
sim_true_latitude: 34.69395823388367
sim_true_longitude: 137.42061703124398
sim_true_wheel_angular_velo:
- 8.09288538618532
- 8.21906644310484
sim_gnss_error_en:
- 0.1915004804405101
- -0.2876349991190835
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
