ublox_latitude: 34.6948382
ublox_longitude: 137.4207278
wit_EKF_rpy:
- 0.1955874696187498
- -0.012698748674200858
- -73.61943090665687
whill_local_position_xyz:
- 28.24922786101151
- 89.81305839426882
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10684410622215354
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.192592592592593
- 8.266666666666667
sim_time: 99.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008817869880287732
- -0.004099009633196008
- 0.019150602321578888
wit_linear_acceleration_xyz:
- -0.020054956640309433
- 0.05843745840825505
- 9.778478854531471
wit_magnetic_field_xyz:
- 15.101548325934926
- 22.289347958818826
- -31.914435254345364
sim_true_position_xy:
- 65.28197966106589
- -18.759885662865027
sim_true_heading: -1.2601798611671662
sim_true_latitude: 34.69483089091064
sim_true_longitude: 137.4207124847481
sim_true_wheel_angular_velo:
- 8.190591131296458
- 8.25676510092145
sim_gnss_error_en:
- 1.3994312205045292
- 0.8155374135816128
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
