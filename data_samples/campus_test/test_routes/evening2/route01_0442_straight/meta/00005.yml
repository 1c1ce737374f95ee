ublox_latitude: 34.6939714
ublox_longitude: 137.4206593
wit_EKF_rpy:
- 0.1371945337973103
- 0.3016236722887147
- 104.57466085439252
whill_local_position_xyz:
- 50.98645225198091
- 87.59501442243571
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.057736168655150605
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.422222222222222
- 8.155555555555555
sim_time: 111.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00234346482550327
- 0.0013106902593626535
- -0.05263862753159569
wit_linear_acceleration_xyz:
- -0.018110672389383416
- -0.042016830850191526
- 9.772073618980517
wit_magnetic_field_xyz:
- 5.436583260657651
- -35.41661264573735
- -32.04528135155809
sim_true_position_xy:
- 60.42160194287336
- -114.69383695000052
sim_true_heading: 1.8047442716323943
sim_true_latitude: 34.69396611489799
sim_true_longitude: 137.42065943193347
sim_true_wheel_angular_velo:
- 8.322490104150392
- 8.15872123423671
sim_gnss_error_en:
- -0.010123836798628293
- 0.5857966246499172
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
