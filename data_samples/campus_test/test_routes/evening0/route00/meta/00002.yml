ublox_latitude: 34.6957754
ublox_longitude: 137.418629
wit_EKF_rpy:
- 0.17673047311487772
- 0.13165828860347437
- 112.61642674729232
whill_local_position_xyz:
- 0.056999955595969085
- 6.036374523546955e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.002220631029233909
whill_steering: 0.02
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.488888888888889
- 1.5185185185185186
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006883159482700427
- -0.001502385456936266
- 0.011418599356203717
wit_linear_acceleration_xyz:
- 0.46629480787991423
- 0.03278027722162879
- 9.832552592691645
wit_magnetic_field_xyz:
- -0.4230765707836715
- -36.68647491863904
- -31.966778636099793
sim_true_position_xy:
- -125.90666032088096
- 87.76558483039024
sim_true_heading: 1.9800551917306626
sim_true_latitude: 34.69579113642292
sim_true_longitude: 137.41862584419505
sim_true_wheel_angular_velo:
- 1.4957700235734497
- 1.5247671807348089
sim_gnss_error_en:
- 0.2885413164723369
- -1.746826256558219
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
