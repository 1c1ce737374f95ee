ublox_latitude: 34.6957777
ublox_longitude: 137.4185778
wit_EKF_rpy:
- -0.06346755740104558
- -0.05738796969929754
- 128.0951126044185
whill_local_position_xyz:
- 4.77773618985534
- 0.16304345443205048
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.2533620747368426
whill_steering: 0.36
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.718518518518518
- 7.666666666666667
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0003432966175276861
- 0.002267059257666901
- 0.2696337880517529
wit_linear_acceleration_xyz:
- -0.023477096566095857
- 0.2795511810985523
- 9.84039401096902
wit_magnetic_field_xyz:
- -7.348639811697138
- -33.1139290661899
- -31.90263265377799
sim_true_position_xy:
- -130.14774447555138
- 85.75797631381606
sim_true_heading: 2.2315466875633767
sim_true_latitude: 34.69577303873403
sim_true_longitude: 137.41857955695764
sim_true_wheel_angular_velo:
- 6.742668173229534
- 7.617044019283091
sim_gnss_error_en:
- -0.16531219917197254
- 0.51828612461383
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
