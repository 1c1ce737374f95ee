ublox_latitude: 34.6941012
ublox_longitude: 137.4207141
wit_EKF_rpy:
- -0.19728767854275886
- 0.46160459962098893
- 20.48040654871021
whill_local_position_xyz:
- 10.293153609732116
- 10.481051726945303
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6796356496072034
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.148148148148149
- 8.325925925925926
sim_time: 19.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00017846651140780424
- 0.0019477303418813053
- 0.029135030364835123
wit_linear_acceleration_xyz:
- -0.04610731982476231
- 0.003440009551014467
- 9.860145870862974
wit_magnetic_field_xyz:
- 40.88998906963046
- -11.647415832029175
- -31.339855737507953
sim_true_position_xy:
- 65.25448857498569
- -99.70155561684508
sim_true_heading: 0.34075324752753344
sim_true_latitude: 34.69410125935809
sim_true_longitude: 137.42071217846149
sim_true_wheel_angular_velo:
- 8.178999482881869
- 8.26686353946848
sim_gnss_error_en:
- 0.17697160661470424
- -0.0020030401652513935
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
