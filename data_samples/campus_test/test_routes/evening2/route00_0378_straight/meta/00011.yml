ublox_latitude: 34.6948338
ublox_longitude: 137.4206779
wit_EKF_rpy:
- 0.06217263751470536
- -0.2798626862759626
- -73.07881441678725
whill_local_position_xyz:
- 26.47919292333175
- 88.50236593139539
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0558428009546405
whill_steering: 0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.296296296296296
sim_time: 97.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.001013560236843021
- -0.001841307321336285
- -0.004134118880962906
wit_linear_acceleration_xyz:
- -0.007613899645513182
- 0.00937978296058352
- 9.814924313433803
wit_magnetic_field_xyz:
- 15.326048044993229
- 22.542954937642623
- -30.73868537364019
sim_true_position_xy:
- 62.769000917185195
- -19.55673394799016
sim_true_heading: -1.2757574509456449
sim_true_latitude: 34.69482370804809
sim_true_longitude: 137.42068505814586
sim_true_wheel_angular_velo:
- 8.286475530359507
- 8.289063312136399
sim_gnss_error_en:
- -0.6548253323029309
- 1.1250087004698788
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.99
sim_perturbation: ''
