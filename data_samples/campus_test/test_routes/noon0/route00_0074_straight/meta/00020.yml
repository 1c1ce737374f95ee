ublox_latitude: 34.6941412
ublox_longitude: 137.4207009
wit_EKF_rpy:
- 0.053890191421692185
- 0.06112401646349065
- 16.629178544061247
whill_local_position_xyz:
- 9.904693953577771
- 15.185339938248923
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6123130436250295
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.274074074074074
sim_time: 23.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019988352960882104
- -8.459257427868394e-05
- 0.013090263606045935
wit_linear_acceleration_xyz:
- 0.0006480290473827529
- 0.025013299315432183
- 9.8077643623435
wit_magnetic_field_xyz:
- 40.82016359139746
- -9.711394767777184
- -31.67529410421751
sim_true_position_xy:
- 63.83596818137245
- -95.15966748441029
sim_true_heading: 0.2720865214202197
sim_true_latitude: 34.69414220133928
sim_true_longitude: 137.42069669726925
sim_true_wheel_angular_velo:
- 8.237991882447893
- 8.278745144940206
sim_gnss_error_en:
- 0.3840863886400512
- -0.11203554821723623
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
