ublox_latitude: 34.6957867
ublox_longitude: 137.4185878
wit_EKF_rpy:
- -0.17123028644719335
- 0.03245058803916725
- 118.77387838362803
whill_local_position_xyz:
- 3.981682077426791
- 0.030991618492941936
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09004621231115682
whill_steering: 0.28
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.82962962962963
- 7.407407407407407
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006812516135609114
- 0.0030280521130795195
- 0.14914534051779718
wit_linear_acceleration_xyz:
- -0.005572927901738721
- 0.12953734998141544
- 9.839691899110756
wit_magnetic_field_xyz:
- -3.3348704894732806
- -35.360804202717006
- -30.619536599940236
sim_true_position_xy:
- -129.47093601211537
- 86.19343576342708
sim_true_heading: 2.068278967632647
sim_true_latitude: 34.69577696417611
sim_true_longitude: 137.4185869436334
sim_true_wheel_angular_velo:
- 6.858385798931361
- 7.350189484615483
sim_gnss_error_en:
- 0.0814780107473595
- 1.0784038527597999
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
