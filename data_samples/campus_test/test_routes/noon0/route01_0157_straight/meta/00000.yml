ublox_latitude: 34.6946944
ublox_longitude: 137.4205173
wit_EKF_rpy:
- 0.15390428137113138
- 0.30890514130405466
- -159.7180708076994
whill_local_position_xyz:
- 38.74297361494805
- 4.908111360483361
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5771314927878142
whill_steering: -0.09
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.274074074074074
- 7.955555555555556
sim_time: 39.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003675803491279106
- -0.0027287294022813207
- -0.07508061644074798
wit_linear_acceleration_xyz:
- 0.002761574954232779
- -0.0664663988811178
- 9.79210652953723
wit_magnetic_field_xyz:
- -23.102033465438296
- -1.7094299805790127
- -31.617192738870237
sim_true_position_xy:
- 47.96198499855358
- -32.849307897961694
sim_true_heading: -2.814560583247507
sim_true_latitude: 34.69470388576041
sim_true_longitude: 137.42052345426373
sim_true_wheel_angular_velo:
- 8.26603951693348
- 8.014908234754525
sim_gnss_error_en:
- -0.5604505013151571
- -1.0498437086051
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.09
- 1.0
sim_perturbation: ''
