ublox_latitude: 34.693967
ublox_longitude: 137.4206432
wit_EKF_rpy:
- -0.17118074511286213
- -0.15058075190759465
- 103.03063619673824
whill_local_position_xyz:
- 54.688745239374185
- 86.2825841214979
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.12640029651766266
whill_steering: -0.04
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.148148148148149
sim_time: 115.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0019292412503344142
- -0.0004941540389688579
- -0.06594368267065771
wit_linear_acceleration_xyz:
- -0.0187523311964315
- -0.10990313646494569
- 9.77574941151628
wit_magnetic_field_xyz:
- 5.274016232521773
- -35.55717565455845
- -31.268746907274032
sim_true_position_xy:
- 59.1878804440409
- -115.04755592311027
sim_true_heading: 1.7827003122820297
sim_true_latitude: 34.69396292644502
sim_true_longitude: 137.42064596726482
sim_true_wheel_angular_velo:
- 8.324747843207103
- 8.118546756495226
sim_gnss_error_en:
- -0.24964998944209577
- 0.4501526420769208
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 0.99
sim_perturbation: ''
