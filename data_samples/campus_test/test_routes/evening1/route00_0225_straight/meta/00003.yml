ublox_latitude: 34.6944736
ublox_longitude: 137.4205778
wit_EKF_rpy:
- -0.016744443393410476
- 0.07942774805821454
- 18.540036945561663
whill_local_position_xyz:
- 7.4881625318455844
- 53.80726686500236
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6239768280163158
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.222222222222223
sim_time: 57.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0032435581581361423
- 0.0008628345666900313
- 0.01452564203172298
wit_linear_acceleration_xyz:
- -0.013584291980234173
- 0.01291486574146725
- 9.79912039996217
wit_magnetic_field_xyz:
- 40.90276911956024
- -10.26055330772636
- -32.52214607922075
sim_true_position_xy:
- 52.47731636166645
- -58.011010919288196
sim_true_heading: 0.2872306510339797
sim_true_latitude: 34.69447707069645
sim_true_longitude: 137.42057273276032
sim_true_wheel_angular_velo:
- 8.220106395397911
- 8.260090966616788
sim_gnss_error_en:
- 0.46219108276226334
- -0.37994460653843126
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
