ublox_latitude: 34.695806
ublox_longitude: 137.4186277
wit_EKF_rpy:
- 0.050563559449331975
- -0.15581802648765442
- 113.21592329775275
whill_local_position_xyz:
- 0.6561664226666736
- 0.0005370349690061853
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0004923547152474363
whill_steering: 0.01
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 5.718518518518518
- 5.792592592592593
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0016381751686938102
- -0.0016874025283364793
- -0.004246380050189745
wit_linear_acceleration_xyz:
- 0.3488547336051351
- 0.0067982943712456756
- 9.793001351638496
wit_magnetic_field_xyz:
- 0.3751756681982997
- -35.76619672685296
- -32.3781317050739
sim_true_position_xy:
- -126.44489979046624
- 87.53301144903602
sim_true_heading: 1.9783233570256327
sim_true_latitude: 34.695789039873475
sim_true_longitude: 137.41861996983937
sim_true_wheel_angular_velo:
- 5.794897439868295
- 5.793131048789817
sim_gnss_error_en:
- 0.705632142040863
- 1.8810220166075504
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
