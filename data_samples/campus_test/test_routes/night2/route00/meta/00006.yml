ublox_latitude: 34.6957789
ublox_longitude: 137.4186173
wit_EKF_rpy:
- 0.048235793459817614
- 0.3182601523016186
- 113.91349073220836
whill_local_position_xyz:
- 0.6573248283783018
- 0.003129589850371528
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.007082219759904183
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 5.785185185185186
- 5.711111111111111
sim_time: 1.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00024131524208397334
- -0.002559569791291613
- 0.007123062003059529
wit_linear_acceleration_xyz:
- 0.31229201189323785
- 0.013488356152397447
- 9.788863175487387
wit_magnetic_field_xyz:
- -0.32936315205131883
- -35.458714055398566
- -32.141739919303156
sim_true_position_xy:
- -126.44207299532921
- 87.5315498954679
sim_true_heading: 1.9847210836902036
sim_true_latitude: 34.69578902669896
sim_true_longitude: 137.41862000069148
sim_true_wheel_angular_velo:
- 5.73817456168274
- 5.755620295059885
sim_gnss_error_en:
- -0.2507741913752769
- -1.124725280993057
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
