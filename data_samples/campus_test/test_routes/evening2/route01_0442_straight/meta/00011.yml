ublox_latitude: 34.6939686
ublox_longitude: 137.4206397
wit_EKF_rpy:
- 0.14816153228102144
- -0.2956902850983281
- 102.55903677233596
whill_local_position_xyz:
- 52.85261693061207
- 87.44256047712494
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.08946604231249834
whill_steering: 0.05
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.274074074074074
sim_time: 113.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017425411859467294
- 0.00025948325504130646
- 0.008967438297831825
wit_linear_acceleration_xyz:
- -0.005200572570036607
- 0.03630042875650517
- 9.757144173974408
wit_magnetic_field_xyz:
- 6.633705586603382
- -35.7450918737748
- -31.862061921764067
sim_true_position_xy:
- 58.59934902660816
- -115.0824270693365
sim_true_heading: 1.7729901240351396
sim_true_latitude: 34.693962612140304
sim_true_longitude: 137.42063954412254
sim_true_wheel_angular_velo:
- 8.25013722425254
- 8.282390474857538
sim_gnss_error_en:
- 0.01742189121950835
- 0.6609981913442727
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 0.99
sim_perturbation: ''
