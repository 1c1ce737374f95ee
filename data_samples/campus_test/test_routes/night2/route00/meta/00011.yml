ublox_latitude: 34.6957766
ublox_longitude: 137.4185994
wit_EKF_rpy:
- 0.0799213434135996
- 0.5086140572929844
- 114.19822150602899
whill_local_position_xyz:
- 1.8844193799073399
- 0.016266151650219895
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.01159757135461538
whill_steering: -0.02
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.992592592592593
- 6.866666666666667
sim_time: 2.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0010053101944527108
- -0.003225973126996508
- -0.005082289544387751
wit_linear_acceleration_xyz:
- 0.012867125013233241
- 0.007127283537881568
- 9.815320537679124
wit_magnetic_field_xyz:
- -0.46186817780997813
- -34.91525428462904
- -31.908777405900803
sim_true_position_xy:
- -127.5597503912206
- 87.03547888367636
sim_true_heading: 1.9895498875379758
sim_true_latitude: 34.69578455483405
sim_true_longitude: 137.4186078023422
sim_true_wheel_angular_velo:
- 6.927748333246858
- 6.906107112769221
sim_gnss_error_en:
- -0.7699249974489862
- -0.878419370318616
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
