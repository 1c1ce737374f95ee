ublox_latitude: 34.6942816
ublox_longitude: 137.4206722
wit_EKF_rpy:
- 0.04263598454572616
- -0.15744605767871864
- -164.15054870065092
whill_local_position_xyz:
- 39.49724295894849
- 52.6636717309941
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5590884772881457
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 8.251851851851852
sim_time: 76.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0017054237921051564
- 6.502574521910986e-05
- 0.003322578645579036
wit_linear_acceleration_xyz:
- 0.015824371517344976
- 0.012818534091258438
- 9.801993042158246
wit_magnetic_field_xyz:
- -22.59011841350469
- -2.5399204602883017
- -30.377292683441325
sim_true_position_xy:
- 61.83269679857237
- -78.47285430472343
sim_true_heading: -2.847336069725473
sim_true_latitude: 34.694292621214466
sim_true_longitude: 137.42067483505264
sim_true_wheel_angular_velo:
- 8.265101672565743
- 8.282106318269504
sim_gnss_error_en:
- -0.24038663735746316
- -1.2281805247999813
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
