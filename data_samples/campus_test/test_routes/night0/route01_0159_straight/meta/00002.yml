ublox_latitude: 34.6946795
ublox_longitude: 137.4205377
wit_EKF_rpy:
- 0.1271495316929985
- 0.08323030398886885
- -162.55186925886844
whill_local_position_xyz:
- 39.30537151877275
- 8.708537363142957
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5467544651434126
whill_steering: 0.07
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.533333333333333
sim_time: 40.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005806954767393466
- 0.0003842405755891434
- 0.07875088481830765
wit_linear_acceleration_xyz:
- -0.0031627108861629546
- 0.11804023457831636
- 9.82607451510294
wit_magnetic_field_xyz:
- -23.31847364639905
- -3.113578000389372
- -30.94333089853212
sim_true_position_xy:
- 48.8652368414869
- -36.344605189651524
sim_true_heading: -2.851762389088458
sim_true_latitude: 34.69467237810109
sim_true_longitude: 137.4205333120987
sim_true_wheel_angular_velo:
- 8.166852657968391
- 8.420797673608009
sim_gnss_error_en:
- 0.3989872660423052
- 0.7947901992808615
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 0.99
sim_perturbation: ''
