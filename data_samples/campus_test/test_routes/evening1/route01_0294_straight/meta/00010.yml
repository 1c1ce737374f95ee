ublox_latitude: 34.6942868
ublox_longitude: 137.420675
wit_EKF_rpy:
- 0.09543067214360691
- -0.11448349500708394
- -163.89214630056676
whill_local_position_xyz:
- 39.8204174047717
- 52.99200111775182
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5436683151186845
whill_steering: 0.04
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 8.42962962962963
- 8.296296296296296
sim_time: 76.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00043123543032627133
- 0.0030452856918091156
- 0.014603069224159593
wit_linear_acceleration_xyz:
- 0.03078072748432875
- 0.034564719225012634
- 9.844064768700246
wit_magnetic_field_xyz:
- -22.96010714882051
- -3.332433379774144
- -31.130154805673783
sim_true_position_xy:
- 61.79182676704187
- -78.3945867261251
sim_true_heading: -2.856485648295879
sim_true_latitude: 34.69429332674349
sim_true_longitude: 137.42067438900744
sim_true_wheel_angular_velo:
- 8.29234894388527
- 8.344818008631139
sim_gnss_error_en:
- 0.05301485160130004
- -0.727935964892454
sim_target_speed: 0.9951457004670691
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.85
sim_perturbation: ''
