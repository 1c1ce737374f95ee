ublox_latitude: 34.6957688
ublox_longitude: 137.4186154
wit_EKF_rpy:
- 0.06474099212088841
- 0.176425909623597
- 113.473961782486
whill_local_position_xyz:
- 1.3850479359414136
- 0.01881283717563048
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.018018497039138666
whill_steering: 0.0
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.785185185185186
- 6.807407407407408
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016840641983697226
- -1.0675279529822387e-05
- 0.0010432913618646897
wit_linear_acceleration_xyz:
- 0.09194940982615496
- 0.010533476049201927
- 9.831309917978272
wit_magnetic_field_xyz:
- -0.28785129740171994
- -36.95866742271794
- -31.63223607942881
sim_true_position_xy:
- -127.101192589968
- 87.23065671908687
sim_true_heading: 1.9956176085238502
sim_true_latitude: 34.69578631428002
sim_true_longitude: 137.41861280705058
sim_true_wheel_angular_velo:
- 6.794206579918802
- 6.793537514183146
sim_gnss_error_en:
- 0.2332325443907252
- -1.941758426203627
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
