ublox_latitude: 34.694832
ublox_longitude: 137.4206641
wit_EKF_rpy:
- 0.008763142646599694
- 0.14318054813800463
- -72.5259476810561
whill_local_position_xyz:
- 25.243748639609553
- 88.42926123150784
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06592466412523791
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.237037037037037
- 8.274074074074074
sim_time: 96.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0001459002574417821
- 0.0001002351354271484
- -0.024104923654968944
wit_linear_acceleration_xyz:
- -0.013429177449435066
- -0.024521657996318093
- 9.820132954640767
wit_magnetic_field_xyz:
- 15.80397369830942
- 22.35648163626741
- -30.62469634854963
sim_true_position_xy:
- 61.58035914493779
- -19.922144830649877
sim_true_heading: -1.2654814723465706
sim_true_latitude: 34.69482041420144
sim_true_longitude: 137.42067208533456
sim_true_wheel_angular_velo:
- 8.318291363628916
- 8.252740592877414
sim_gnss_error_en:
- -0.7359775053030922
- 1.2865204439249243
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
