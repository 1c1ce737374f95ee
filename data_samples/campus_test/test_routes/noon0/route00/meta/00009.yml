ublox_latitude: 34.6957816
ublox_longitude: 137.4186215
wit_EKF_rpy:
- 0.08423574854264612
- 0.12849410773296877
- 114.37593092939233
whill_local_position_xyz:
- 1.3801540741147038
- 0.005135212996246463
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.007999397489248418
whill_steering: 0.01
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.792592592592593
- 6.807407407407408
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0024388394727688505
- -0.0004037809332629783
- 0.010434337171985686
wit_linear_acceleration_xyz:
- 0.12246089061289742
- 0.024178088311001524
- 9.80248357358276
wit_magnetic_field_xyz:
- -0.8873720122753221
- -36.15469175472551
- -31.86183790996134
sim_true_position_xy:
- -127.1030199635119
- 87.24426393997729
sim_true_heading: 1.985714382053965
sim_true_latitude: 34.69578643693918
sim_true_longitude: 137.4186127871044
sim_true_wheel_angular_velo:
- 6.789051039676604
- 6.814532515113686
sim_gnss_error_en:
- 0.7943819009548642
- -0.5331252311366381
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
