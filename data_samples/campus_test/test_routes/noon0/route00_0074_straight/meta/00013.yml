ublox_latitude: 34.6941234
ublox_longitude: 137.4207108
wit_EKF_rpy:
- 0.018495158675134377
- -0.13812581915055247
- 18.02923759113388
whill_local_position_xyz:
- 10.006229097508017
- 13.016232254814271
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6370808835439883
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.325925925925926
- 8.222222222222223
sim_time: 21.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001858017914192006
- -0.0011482785819359738
- -0.030630101699819993
wit_linear_acceleration_xyz:
- 0.012524737200370952
- -0.035122457964153364
- 9.80433395982578
wit_magnetic_field_xyz:
- 40.879620793211174
- -11.425433149430543
- -31.22795107516181
sim_true_position_xy:
- 64.4315675700685
- -97.25174734616162
sim_true_heading: 0.2968912501931644
sim_true_latitude: 34.69412334268974
sim_true_longitude: 137.42070319740225
sim_true_wheel_angular_velo:
- 8.348667990252544
- 8.243796032622479
sim_gnss_error_en:
- 0.6971090237334238
- 0.011864137351776771
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
