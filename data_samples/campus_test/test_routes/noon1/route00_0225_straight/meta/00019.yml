ublox_latitude: 34.694543
ublox_longitude: 137.4205677
wit_EKF_rpy:
- 0.26492828485460584
- -0.020890847247585706
- 16.822790856564886
whill_local_position_xyz:
- 7.7784031761437165
- 61.31052595581479
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6192141494900028
whill_steering: 0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.222222222222223
- 8.296296296296296
sim_time: 61.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0026356126249602115
- -0.0010555946629236656
- 0.024477094070340565
wit_linear_acceleration_xyz:
- -0.007524347846472386
- 0.07411150025201813
- 9.837044364728204
wit_magnetic_field_xyz:
- 41.239036815928266
- -10.665867354320152
- -31.96589279916911
sim_true_position_xy:
- 50.2798532041877
- -50.80541938244372
sim_true_heading: 0.30333536930153393
sim_true_latitude: 34.69454202408634
sim_true_longitude: 137.42054875027168
sim_true_wheel_angular_velo:
- 8.249976239516172
- 8.324068979974802
sim_gnss_error_en:
- 1.7403776959845236
- 0.11269078142127047
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 1.0
sim_perturbation: ''
