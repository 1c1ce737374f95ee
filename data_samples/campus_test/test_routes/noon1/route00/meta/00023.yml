ublox_latitude: 34.6957624
ublox_longitude: 137.4185845
wit_EKF_rpy:
- 0.2075115306236104
- -0.14942130786267258
- 134.99070172596618
whill_local_position_xyz:
- 5.0789144927441034
- 0.32419847775553
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.3657306050668426
whill_steering: 0.4
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.607407407407408
- 7.614814814814815
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0010013589785488812
- -0.0010116232985394992
- 0.3209389210341955
wit_linear_acceleration_xyz:
- -0.018827207078634986
- 0.37611764855561247
- 9.822873665085087
wit_magnetic_field_xyz:
- -9.621340434103177
- -31.41279561285485
- -31.424293254524265
sim_true_position_xy:
- -130.38246167478096
- 85.47555477013627
sim_true_heading: 2.3454294454634965
sim_true_latitude: 34.695770492875454
sim_true_longitude: 137.4185769952786
sim_true_wheel_angular_velo:
- 6.623978075895795
- 7.6509792131487
sim_gnss_error_en:
- 0.6876948013419502
- -0.9019499638123112
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
