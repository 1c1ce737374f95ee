ublox_latitude: 34.6942752
ublox_longitude: 137.4206781
wit_EKF_rpy:
- 0.1265240967895203
- -0.04197130942631669
- -161.92658018883617
whill_local_position_xyz:
- 39.836402498952104
- 54.23855872190055
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.577176869092923
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 2.0
- 2.0
sim_time: 77.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006055651179159455
- 0.0018500006443282035
- 0.009592127430791976
wit_linear_acceleration_xyz:
- -0.492791223198117
- 0.0245840410975489
- 9.840803418008896
wit_magnetic_field_xyz:
- -22.95787456409739
- -2.5311603512169936
- -31.27215901560907
sim_true_position_xy:
- 62.164863912072555
- -79.60171483333039
sim_true_heading: -2.822664107202092
sim_true_latitude: 34.69428244531971
sim_true_longitude: 137.42067846020382
sim_true_wheel_angular_velo:
- 1.9717851774568653
- 2.0038726897025487
sim_gnss_error_en:
- -0.031319408926232195
- -0.8049692346208767
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
