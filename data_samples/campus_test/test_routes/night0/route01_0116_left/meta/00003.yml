ublox_latitude: 34.6947632
ublox_longitude: 137.4205534
wit_EKF_rpy:
- 0.1445370461370825
- 0.28623683450711845
- 109.74939934425086
whill_local_position_xyz:
- 35.126563815206076
- -0.06426498399410892
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0037249928189973425
whill_steering: 0.07
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 6.666666666666667
- 6.874074074074074
sim_time: 29.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010492511222592127
- -0.000660589550778751
- 0.037466600414741605
wit_linear_acceleration_xyz:
- -0.0379511632910684
- 0.0614510206128864
- 9.820640069099138
wit_magnetic_field_xyz:
- 1.5562679792995218
- -35.66411391805138
- -31.847367822897667
sim_true_position_xy:
- 50.1291288694868
- -26.771355911685788
sim_true_heading: 1.8879722094138938
sim_true_latitude: 34.69475867406606
sim_true_longitude: 137.42054710670413
sim_true_wheel_angular_velo:
- 6.677205322422392
- 6.789554117673914
sim_gnss_error_en:
- 0.5792754367923678
- 0.49858863501064543
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 0.8
sim_perturbation: ''
