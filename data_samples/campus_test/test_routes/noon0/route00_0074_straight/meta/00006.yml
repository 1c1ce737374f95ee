ublox_latitude: 34.6941019
ublox_longitude: 137.4207178
wit_EKF_rpy:
- 0.10792507882386693
- 0.15229881793399555
- 19.335597613591375
whill_local_position_xyz:
- 10.194382829091648
- 10.869159046539648
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6632070975299247
whill_steering: -0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.222222222222223
sim_time: 20.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002273519568788653
- -0.0008123571579499638
- 0.01724762209784039
wit_linear_acceleration_xyz:
- -0.026094547122951787
- 0.03937347822715363
- 9.816893296042064
wit_magnetic_field_xyz:
- 40.64727296437885
- -12.08182155264457
- -31.94410039831728
sim_true_position_xy:
- 65.10637984663134
- -99.30158545802477
sim_true_heading: 0.32330250317213904
sim_true_latitude: 34.694104864814086
sim_true_longitude: 137.42071056205413
sim_true_wheel_angular_velo:
- 8.189318333135477
- 8.236919692950874
sim_gnss_error_en:
- 0.6670187744374451
- -0.3314788586658827
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.98
sim_perturbation: ''
