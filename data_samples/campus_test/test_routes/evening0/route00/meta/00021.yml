ublox_latitude: 34.6957559
ublox_longitude: 137.4185844
wit_EKF_rpy:
- 0.03640343446092911
- -0.05796853569838231
- 124.73302775271048
whill_local_position_xyz:
- 4.571231662562948
- 0.20228855274580285
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.214041183149017
whill_steering: 0.35
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.859259259259259
- 7.614814814814815
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0010012064612534117
- -0.0014038292932733703
- 0.23917389872670788
wit_linear_acceleration_xyz:
- -0.0011895440188305559
- 0.2633445365213031
- 9.806416618800196
wit_magnetic_field_xyz:
- -5.59307967191063
- -36.98499355173241
- -31.274969691147792
sim_true_position_xy:
- -129.953155707629
- 85.80237831889887
sim_true_heading: 2.1914892249176487
sim_true_latitude: 34.69577343901116
sim_true_longitude: 137.41858168070837
sim_true_wheel_angular_velo:
- 6.8565594884818815
- 7.624575135312591
sim_gnss_error_en:
- 0.25316138797621596
- -1.9507869343881694
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
