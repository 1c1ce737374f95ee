ublox_latitude: 34.6941722
ublox_longitude: 137.4206804
wit_EKF_rpy:
- -0.280613480819465
- 0.07698937224097839
- 17.481241894660062
whill_local_position_xyz:
- 9.672385824556038
- 18.795986885818408
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.624019101937293
whill_steering: -0.04
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.125925925925927
- 8.051851851851852
sim_time: 26.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004793840390275103
- 0.0033979997905887573
- -0.04690945952544555
wit_linear_acceleration_xyz:
- -0.0021374497957572063
- -0.10422335812009878
- 9.859504521624283
wit_magnetic_field_xyz:
- 41.218750802533954
- -10.269854720348746
- -31.23852194672978
sim_true_position_xy:
- 62.74514429702079
- -91.76844816240438
sim_true_heading: 0.28484000623961725
sim_true_latitude: 34.69417277083721
sim_true_longitude: 137.42068479241414
sim_true_wheel_angular_velo:
- 8.143582003266369
- 7.996316680055212
sim_gnss_error_en:
- -0.40523740005324593
- -0.05998270888215068
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.97
sim_perturbation: ''
