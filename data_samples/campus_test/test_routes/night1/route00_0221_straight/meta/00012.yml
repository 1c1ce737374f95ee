ublox_latitude: 34.6944999
ublox_longitude: 137.4205582
wit_EKF_rpy:
- -0.002985876817375893
- 0.25408124248257935
- 17.374510696966816
whill_local_position_xyz:
- 7.450605240429447
- 58.417841089209176
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6485295846842096
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.333333333333334
sim_time: 58.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0010932478778697369
- 0.001404136106136539
- -0.01974221417611133
wit_linear_acceleration_xyz:
- 0.000658632798420952
- -0.02431308394134537
- 9.87371494605222
wit_magnetic_field_xyz:
- 41.084540724390564
- -10.567567295912585
- -32.67197189490141
sim_true_position_xy:
- 51.14506516802413
- -53.8431792179068
sim_true_heading: 0.318844271233635
sim_true_latitude: 34.69451464080058
sim_true_longitude: 137.4205581929416
sim_true_wheel_angular_velo:
- 8.352007082438085
- 8.290052345925512
sim_gnss_error_en:
- 0.0024799924661095957
- -1.6316289648302336
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
