ublox_latitude: 34.694521
ublox_longitude: 137.4205517
wit_EKF_rpy:
- 0.09843078774896953
- 0.2541459600073777
- 15.356527580710477
whill_local_position_xyz:
- 7.338592833930926
- 60.280038248560395
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6131139971872699
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.25925925925926
- 8.266666666666667
sim_time: 59.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005644620116936267
- 0.001598891309384317
- -0.020888055365449597
wit_linear_acceleration_xyz:
- 0.0007227396986566642
- -0.00807200585920555
- 9.85673362278479
wit_magnetic_field_xyz:
- 41.99747027114445
- -9.479146166598007
- -32.49102270848181
sim_true_position_xy:
- 50.592198914570844
- -52.0643048566274
sim_true_heading: 0.2836810274919155
sim_true_latitude: 34.69453067611438
sim_true_longitude: 137.42055215911228
sim_true_wheel_angular_velo:
- 8.277567197367011
- 8.216483094143614
sim_gnss_error_en:
- -0.04063605034865507
- -1.0681129218034948
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
