ublox_latitude: 34.694117
ublox_longitude: 137.4207173
wit_EKF_rpy:
- -0.03458354525014594
- 0.19556876365410858
- 18.468968335225057
whill_local_position_xyz:
- 10.028064320349154
- 12.706724635898162
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6455666535154916
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.325925925925926
- 8.214814814814815
sim_time: 21.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019178735179461723
- -0.0005184215346282262
- -0.03180348855470328
wit_linear_acceleration_xyz:
- -0.00018790272918229114
- -0.04566719899182714
- 9.820676399329777
wit_magnetic_field_xyz:
- 40.75156191738472
- -11.315555851121
- -31.76054640703284
sim_true_position_xy:
- 64.52371596483506
- -97.54854458801782
sim_true_heading: 0.3052511039075405
sim_true_latitude: 34.69412066726786
sim_true_longitude: 137.4207042030747
sim_true_wheel_angular_velo:
- 8.331783379061159
- 8.22232553495442
sim_gnss_error_en:
- 1.2000409747687466
- -0.4086328355417329
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
