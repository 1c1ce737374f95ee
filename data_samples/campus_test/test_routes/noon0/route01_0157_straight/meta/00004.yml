ublox_latitude: 34.6946861
ublox_longitude: 137.4205253
wit_EKF_rpy:
- 0.1295258334298717
- -0.052512469869366224
- -164.07314690839337
whill_local_position_xyz:
- 38.78410558966023
- 6.137893918649313
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5010627064708222
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.133333333333333
sim_time: 40.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003622260532088509
- -0.0011843399723416583
- -0.05998089071435276
wit_linear_acceleration_xyz:
- -0.03551939730380181
- -0.05348388430557765
- 9.737993366522158
wit_magnetic_field_xyz:
- -23.919560410473146
- -3.37375403276109
- -31.71890250213298
sim_true_position_xy:
- 48.31189625179345
- -34.03374605897602
sim_true_heading: -2.8904561335851278
sim_true_latitude: 34.69469320887722
sim_true_longitude: 137.4205272731067
sim_true_wheel_angular_velo:
- 8.36502111307631
- 8.171999432697989
sim_gnss_error_en:
- -0.17621193612381864
- -0.7937218832154308
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
