ublox_latitude: 34.6942867
ublox_longitude: 137.4206771
wit_EKF_rpy:
- -0.14229366138377028
- -0.46129759888725147
- -164.0798941817038
whill_local_position_xyz:
- 39.39086156908157
- 52.77204000614826
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5522772705122072
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.170370370370371
- 8.22962962962963
sim_time: 77.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002472429164772915
- 0.002878999279798561
- -0.009665033000465955
wit_linear_acceleration_xyz:
- 0.012321156053733035
- -0.03943469470088029
- 9.810493578548561
wit_magnetic_field_xyz:
- -22.791895204455972
- -3.705108498847727
- -31.529503424078236
sim_true_position_xy:
- 61.753012687646816
- -78.25349726463214
sim_true_heading: -2.8590406781702398
sim_true_latitude: 34.694294598566955
sim_true_longitude: 137.42067396540529
sim_true_wheel_angular_velo:
- 8.214893013811375
- 8.17432223788708
sim_gnss_error_en:
- 0.28782917221748777
- -0.8722510473584624
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
