ublox_latitude: 34.6948569
ublox_longitude: 137.4207914
wit_EKF_rpy:
- 0.007233362380706102
- -0.1946950728241832
- -71.21795934491811
whill_local_position_xyz:
- 36.642381991677425
- 89.22291271596274
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.08826489283113162
whill_steering: 0.0
whill_throttle: 0.0
whill_LR_wheel_angular_velo:
- 0.6592592592592593
- 0.6518518518518519
sim_time: 106.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0006139705307953945
- -0.001815514003286506
- -0.0017592614992331705
wit_linear_acceleration_xyz:
- -0.1555416853710881
- 0.0013704188279840702
- 9.813533661411896
wit_magnetic_field_xyz:
- 16.1682364738571
- 22.75986200835396
- -30.258685013104213
sim_true_position_xy:
- 72.5439915223024
- -16.425832551290604
sim_true_heading: -1.2435188070978034
sim_true_latitude: 34.69485193024803
sim_true_longitude: 137.42079174223693
sim_true_wheel_angular_velo:
- 0.6585857967565837
- 0.6625674780116129
sim_gnss_error_en:
- -0.031000525993208322
- 0.546805636367828
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.0
sim_perturbation: ''
