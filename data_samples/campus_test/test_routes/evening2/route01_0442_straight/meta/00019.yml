ublox_latitude: 34.6939634
ublox_longitude: 137.4206142
wit_EKF_rpy:
- 0.18412577927772558
- 0.1500174246143688
- 105.71739832627604
whill_local_position_xyz:
- 55.34348928771688
- 87.2940304700256
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.028644618909592717
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.325925925925926
- 8.28888888888889
sim_time: 115.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017075942177916113
- 0.0016447024601494568
- 0.017666796962900955
wit_linear_acceleration_xyz:
- -0.014524892403824314
- 0.05319994147015462
- 9.791021728060509
wit_magnetic_field_xyz:
- 4.89448847238796
- -36.29799756001427
- -32.39155141343045
sim_true_position_xy:
- 56.18220146359997
- -115.6538478438648
sim_true_heading: 1.8340123230279133
sim_true_latitude: 34.69395746132381
sim_true_longitude: 137.4206131637144
sim_true_wheel_angular_velo:
- 8.240881084992084
- 8.294349274302283
sim_gnss_error_en:
- 0.09449622307153227
- 0.6550723682299182
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
