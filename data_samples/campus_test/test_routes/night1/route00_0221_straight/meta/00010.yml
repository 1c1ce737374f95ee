ublox_latitude: 34.6944955
ublox_longitude: 137.420557
wit_EKF_rpy:
- 0.010409474810458721
- 0.15758978313509797
- 17.7464381085175
whill_local_position_xyz:
- 7.50156750082217
- 57.795731780223086
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6554033275355835
whill_steering: -0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.303703703703704
- 8.325925925925926
sim_time: 57.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0026799326488230165
- 0.002032804999214409
- -0.005198620064842912
wit_linear_acceleration_xyz:
- -0.0159140224099963
- -0.0038583673324903405
- 9.825650689683119
wit_magnetic_field_xyz:
- 40.7914784309285
- -11.344412800486126
- -33.3115545011199
sim_true_position_xy:
- 51.34284920434914
- -54.43453890217695
sim_true_heading: 0.32553950867184067
sim_true_latitude: 34.69450931010399
sim_true_longitude: 137.42056035150398
sim_true_wheel_angular_velo:
- 8.313854337053089
- 8.296191667536753
sim_gnss_error_en:
- -0.3103833411151881
- -1.5333716292879573
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 1.0
sim_perturbation: ''
