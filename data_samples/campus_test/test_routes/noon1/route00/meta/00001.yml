ublox_latitude: 34.6957826
ublox_longitude: 137.4186324
wit_EKF_rpy:
- 0.2891655839035612
- 0.2991407623255403
- 114.09466102639684
whill_local_position_xyz:
- 0.013472222214692811
- -4.369806290586826e-07
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -4.1459400864621585e-05
whill_steering: -0.01
whill_throttle: 0.4
whill_LR_wheel_angular_velo:
- 0.5703703703703704
- 0.5703703703703704
sim_time: 0.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0006353029194261031
- -0.00048258331601913336
- 0.0017741174128249365
wit_linear_acceleration_xyz:
- 0.27084208458904835
- 0.04975988026593565
- 9.840854767549303
wit_magnetic_field_xyz:
- -0.2921775594818306
- -35.76637111128518
- -32.492600706517024
sim_true_position_xy:
- -125.86977780688538
- 87.78155024773766
sim_true_heading: 1.9779921586984184
sim_true_latitude: 34.69579128034431
sim_true_longitude: 137.4186262467315
sim_true_wheel_angular_velo:
- 0.5679322829992601
- 0.5679322829992601
sim_gnss_error_en:
- 0.5655596968845313
- -0.9584618291992256
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
