ublox_latitude: 34.6958113
ublox_longitude: 137.4186293
wit_EKF_rpy:
- 0.06111435827671002
- 0.326744905168011
- 113.25207905151657
whill_local_position_xyz:
- 0.14122214390587093
- 0.00014074284633503945
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.0012293348434649655
whill_steering: 0.0
whill_throttle: 0.8
whill_LR_wheel_angular_velo:
- 2.674074074074074
- 2.7037037037037037
sim_time: 0.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005802949970232837
- -0.0002965057237582379
- -0.002435139757823239
wit_linear_acceleration_xyz:
- 0.5773470326621337
- 0.009994804281924178
- 9.81726750546577
wit_magnetic_field_xyz:
- -0.5769628068281507
- -35.8310872452954
- -32.01970401588941
sim_true_position_xy:
- -125.98052240795987
- 87.73363590386083
sim_true_heading: 1.9791481544473353
sim_true_latitude: 34.695790848417055
sim_true_longitude: 137.41862503806283
sim_true_wheel_angular_velo:
- 2.702509929384255
- 2.6963446187233697
sim_gnss_error_en:
- 0.3927505857240714
- 2.2637858775143234
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
