ublox_latitude: 34.6946416
ublox_longitude: 137.4205495
wit_EKF_rpy:
- 0.23564302132915557
- 0.09937389101970324
- -164.36965534098593
whill_local_position_xyz:
- 39.28758395281204
- 13.05105486934524
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5215144487855652
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.281481481481482
- 8.355555555555556
sim_time: 43.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013756559794041038
- -0.0013376749573076477
- -0.012387165970006988
wit_linear_acceleration_xyz:
- -0.028143059338499945
- 0.02232945969858733
- 9.819978956647759
wit_magnetic_field_xyz:
- -23.886298782135214
- -3.88210362792107
- -30.22907622026051
sim_true_position_xy:
- 50.2157267738694
- -40.44693973553907
sim_true_heading: -2.8768838613807177
sim_true_latitude: 34.694635398410234
sim_true_longitude: 137.4205480510165
sim_true_wheel_angular_velo:
- 8.290909322291117
- 8.25216885682276
sim_gnss_error_en:
- 0.13719531427191048
- 0.6872833303684677
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
