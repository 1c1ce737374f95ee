ublox_latitude: 34.6941385
ublox_longitude: 137.4206954
wit_EKF_rpy:
- -0.08686783409215842
- 0.3604390133793773
- 16.8123825245784
whill_local_position_xyz:
- 9.98014811183302
- 14.827528866848688
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6144029960948625
whill_steering: 0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.451851851851853
sim_time: 23.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -3.7210919978775565e-05
- 0.0051274841580115
- 0.0269884188793662
wit_linear_acceleration_xyz:
- -0.03975055497602121
- 0.020003951913024707
- 9.851119121096378
wit_magnetic_field_xyz:
- 41.03579068611409
- -10.248727298779238
- -31.354737130263487
sim_true_position_xy:
- 63.95424604822263
- -95.55266670662589
sim_true_heading: 0.2754088795829799
sim_true_latitude: 34.69413865872338
sim_true_longitude: 137.42069798810837
sim_true_wheel_angular_velo:
- 8.282961625893074
- 8.372662311517301
sim_gnss_error_en:
- -0.23519465788999094
- -0.01403404503003998
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.99
sim_perturbation: ''
