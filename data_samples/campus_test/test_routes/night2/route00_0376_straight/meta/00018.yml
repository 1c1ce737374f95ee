ublox_latitude: 34.6948155
ublox_longitude: 137.4206756
wit_EKF_rpy:
- 0.22930346436059618
- 0.0888831353881464
- -71.84830270513275
whill_local_position_xyz:
- 25.992054540145762
- 89.02140097391639
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08563692038974907
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.281481481481482
sim_time: 98.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009760051417317733
- -0.002392221260728371
- 0.034229476967488896
wit_linear_acceleration_xyz:
- -0.03745971710913691
- 0.08082588550722639
- 9.822295889379367
wit_magnetic_field_xyz:
- 16.317314093856666
- 23.739051599122725
- -30.865339665361912
sim_true_position_xy:
- 62.471954908547914
- -19.68022839610211
sim_true_heading: -1.2553659906767929
sim_true_latitude: 34.694822594851765
sim_true_longitude: 137.42068181618947
sim_true_wheel_angular_velo:
- 8.219535336055694
- 8.32670199639866
sim_gnss_error_en:
- -0.5714582815361122
- -0.7875847679922507
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
