ublox_latitude: 34.6957659
ublox_longitude: 137.4185942
wit_EKF_rpy:
- 0.1549710756456455
- -0.21118257098675955
- 120.40298008798098
whill_local_position_xyz:
- 4.039504833966565
- 0.0862868509477106
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.11160146168220982
whill_steering: 0.28
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.814814814814815
- 7.333333333333334
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0021968468607013085
- -0.0012388330436501806
- 0.16366466621207776
wit_linear_acceleration_xyz:
- 0.013927793181826058
- 0.19924147841198803
- 9.807752346771306
wit_magnetic_field_xyz:
- -4.3751259099629065
- -35.0091350131831
- -31.094083558866334
sim_true_position_xy:
- -129.51597297328794
- 86.11624601077158
sim_true_heading: 2.089155498072876
sim_true_latitude: 34.695776268359865
sim_true_longitude: 137.41858645210812
sim_true_wheel_angular_velo:
- 6.828351354217663
- 7.355480210887219
sim_gnss_error_en:
- 0.7131381351469163
- -1.1489083038424557
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
