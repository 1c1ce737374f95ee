ublox_latitude: 34.6957774
ublox_longitude: 137.4186284
wit_EKF_rpy:
- 0.01895463599100212
- 0.11044433960045584
- 112.9641605832796
whill_local_position_xyz:
- 0.2751627511968624
- 0.0012976008968424244
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.008608103330527708
whill_steering: 0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 4.02962962962963
- 4.074074074074074
sim_time: 1.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.002283780081309722
- -0.001456629879345226
- 0.016550911448484272
wit_linear_acceleration_xyz:
- 0.6922432066360108
- 0.012652215697800924
- 9.788187429761203
wit_magnetic_field_xyz:
- -0.32004179716216297
- -36.90709912599904
- -31.696371034844482
sim_true_position_xy:
- -126.09794156010057
- 87.68184872874679
sim_true_heading: 1.986344441096601
sim_true_latitude: 34.69579038157816
sim_true_longitude: 137.41862375654813
sim_true_wheel_angular_velo:
- 4.026907355719706
- 4.075695182929378
sim_gnss_error_en:
- 0.4246977074111171
- -1.435567214377669
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
