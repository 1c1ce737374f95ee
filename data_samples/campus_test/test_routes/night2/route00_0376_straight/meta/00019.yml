ublox_latitude: 34.6948139
ublox_longitude: 137.4206824
wit_EKF_rpy:
- 0.01665624852151259
- 0.1439205393791705
- -71.39182319874386
whill_local_position_xyz:
- 26.30083511231517
- 89.04917325801918
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09355174900855567
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.251851851851852
sim_time: 98.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013230972652004008
- -0.003073633066854727
- 0.030439925143022746
wit_linear_acceleration_xyz:
- -0.024629254848673614
- 0.03959201964323039
- 9.805058638007816
wit_magnetic_field_xyz:
- 16.06597717453738
- 22.893169123753495
- -30.969111919125304
sim_true_position_xy:
- 62.766354958747
- -19.58286195945991
sim_true_heading: -1.2476079699315146
sim_true_latitude: 34.694823472522835
sim_true_longitude: 137.420685029266
sim_true_wheel_angular_velo:
- 8.219012155908926
- 8.311469372277069
sim_gnss_error_en:
- -0.23945527499292535
- -1.0666956027459302
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
