ublox_latitude: 34.6946405
ublox_longitude: 137.420562
wit_EKF_rpy:
- 0.09496981974278974
- 0.27388246774306885
- -160.56977443185485
whill_local_position_xyz:
- 39.02398875695781
- 11.908714711190644
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.595285709439252
whill_steering: -0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.244444444444445
- 8.11111111111111
sim_time: 42.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0021387855215765092
- -0.0026810479028884803
- -0.02623870588963171
wit_linear_acceleration_xyz:
- -0.013659100002462723
- -0.012908766064825885
- 9.83065442343735
wit_magnetic_field_xyz:
- -22.50166461729625
- -1.4859679564615613
- -30.596696020938978
sim_true_position_xy:
- 49.858061461409456
- -39.32473777234887
sim_true_heading: -2.8075360570416437
sim_true_latitude: 34.69464551427956
sim_true_longitude: 137.42054414754784
sim_true_wheel_angular_velo:
- 8.212690712478128
- 8.137428623867999
sim_gnss_error_en:
- 1.637450815422027
- -0.5585482416097345
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.05
- 0.99
sim_perturbation: ''
