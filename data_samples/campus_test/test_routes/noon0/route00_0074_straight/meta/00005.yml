ublox_latitude: 34.6940995
ublox_longitude: 137.4207213
wit_EKF_rpy:
- 0.04827292797801813
- -0.29345773014584403
- 19.060550722499862
whill_local_position_xyz:
- 10.222066895784302
- 10.563186947530225
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6585582533788115
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.207407407407407
sim_time: 19.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001752005784253864
- -0.0019822264278935866
- 0.02490738572391409
wit_linear_acceleration_xyz:
- 0.005911647161724747
- 0.03850282470197832
- 9.831621294723583
wit_magnetic_field_xyz:
- 40.801291816540775
- -10.630842120457151
- -31.918671833909347
sim_true_position_xy:
- 65.20349673171351
- -99.59351416475465
sim_true_heading: 0.3186890674735823
sim_true_latitude: 34.69410223327821
sim_true_longitude: 137.4207116219519
sim_true_wheel_angular_velo:
- 8.157952173933708
- 8.230158524141405
sim_gnss_error_en:
- 0.8833350059579604
- -0.30638437277940117
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
