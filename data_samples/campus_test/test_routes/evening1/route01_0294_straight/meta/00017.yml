ublox_latitude: 34.6942764
ublox_longitude: 137.4206778
wit_EKF_rpy:
- 0.02923444863938862
- 0.25195089149010413
- -161.81229725908494
whill_local_position_xyz:
- 39.835968707052494
- 54.297418225086254
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5791715400223758
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 1.3185185185185186
- 1.3185185185185186
sim_time: 77.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.000314843237508885
- 0.002457917889310176
- 0.006415600189666556
wit_linear_acceleration_xyz:
- -0.36545644281495654
- 0.006269875319501895
- 9.831765494722518
wit_magnetic_field_xyz:
- -22.957018370749314
- -2.466446401480412
- -31.137311770247784
sim_true_position_xy:
- 62.184038278147746
- -79.65958435014792
sim_true_heading: -2.8206139596174777
sim_true_latitude: 34.694281923666026
sim_true_longitude: 137.42067866946644
sim_true_wheel_angular_velo:
- 1.299880903006558
- 1.3210342948009666
sim_gnss_error_en:
- -0.08400290118720027
- -0.6126000282387669
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
