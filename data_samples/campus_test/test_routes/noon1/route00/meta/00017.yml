ublox_latitude: 34.6957702
ublox_longitude: 137.4186043
wit_EKF_rpy:
- 0.23252939889780275
- 0.3009158716706299
- 116.8174021062851
whill_local_position_xyz:
- 3.5050697018571686
- 0.04285702465561564
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.048529453720959494
whill_steering: 0.2
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.985185185185186
- 7.296296296296297
sim_time: 4.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016918626900053512
- -0.00205400768396124
- 0.08527292744999035
wit_linear_acceleration_xyz:
- -0.007285730648157072
- 0.12946208203176268
- 9.849493912389558
wit_magnetic_field_xyz:
- -1.8523140701023217
- -34.69035758075313
- -32.580934129190304
sim_true_position_xy:
- -129.04571592569732
- 86.36231441196915
sim_true_heading: 2.0278736505507364
sim_true_latitude: 34.69577848655034
sim_true_longitude: 137.41859158449438
sim_true_wheel_angular_velo:
- 7.016709321826597
- 7.297341365280892
sim_gnss_error_en:
- 1.1661833920891194
- -0.921666528691163
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
