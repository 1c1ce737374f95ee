ublox_latitude: 34.6947223
ublox_longitude: 137.4204794
wit_EKF_rpy:
- -0.03577339771630685
- 0.039924432016398594
- -3.497542837009616
whill_local_position_xyz:
- 6.445695025083242
- 83.78237354141228
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.2788057537508928
whill_steering: -0.3
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.62962962962963
- 7.866666666666667
sim_time: 78.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008349816997624587
- 0.0007682392712368689
- -0.2553861915502419
wit_linear_acceleration_xyz:
- -0.029098729531783114
- -0.3210613382683532
- 9.868511239017538
wit_magnetic_field_xyz:
- 41.60567025379042
- 0.22985811812719464
- -32.5655138047167
sim_true_position_xy:
- 44.075144237393815
- -29.499808030286303
sim_true_heading: -0.04703831201372566
sim_true_latitude: 34.69473407929169
sim_true_longitude: 137.42048103368853
sim_true_wheel_angular_velo:
- 8.64798267710091
- 7.830735051240928
sim_gnss_error_en:
- -0.14541051944887803
- -1.3029178338043392
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.3
- 0.97
sim_perturbation: ''
