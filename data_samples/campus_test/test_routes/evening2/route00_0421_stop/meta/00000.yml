ublox_latitude: 34.6948581
ublox_longitude: 137.4207849
wit_EKF_rpy:
- 0.06163234682583146
- -0.17286728263804468
- -71.6335268212106
whill_local_position_xyz:
- 36.06054716103306
- 89.1736668528609
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08048721436679324
whill_steering: 0.01
whill_throttle: 0.39
whill_LR_wheel_angular_velo:
- 5.555555555555555
- 5.674074074074074
sim_time: 105.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0012461364586123164
- -0.00031543924886724966
- 0.006465549775406255
wit_linear_acceleration_xyz:
- -0.49261835667278403
- 0.01863160763023252
- 9.811980609228412
wit_magnetic_field_xyz:
- 16.00371229293855
- 21.857906104490397
- -30.577351985688452
sim_true_position_xy:
- 71.97017756584094
- -16.61816716012795
sim_true_heading: -1.251265887554689
sim_true_latitude: 34.69485019652904
sim_true_longitude: 137.42078547963786
sim_true_wheel_angular_velo:
- 5.632834082110112
- 5.664800192468531
sim_gnss_error_en:
- -0.05444613182315569
- 0.8712888624991448
sim_target_speed: 0.4936599013304639
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.39
sim_perturbation: ''
