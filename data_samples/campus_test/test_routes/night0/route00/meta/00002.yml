ublox_latitude: 34.6957922
ublox_longitude: 137.4186243
wit_EKF_rpy:
- -0.07906258698666269
- 0.1438652641501793
- 113.62837094120366
whill_local_position_xyz:
- 0.057055555513015
- -2.1098355905882413e-06
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -8.050425367694958e-06
whill_steering: 0.0
whill_throttle: 0.6
whill_LR_wheel_angular_velo:
- 1.4962962962962965
- 1.511111111111111
sim_time: 0.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008124161169170839
- 0.0030431110082705225
- 0.0009421364000281355
wit_linear_acceleration_xyz:
- 0.4642136786122665
- -0.013398745697155767
- 9.827119135434641
wit_magnetic_field_xyz:
- -0.4951806272187498
- -36.51952440124172
- -31.522460224108883
sim_true_position_xy:
- -125.90668142410404
- 87.76563366719341
sim_true_heading: 1.9779921586984184
sim_true_latitude: 34.69579113686314
sim_true_longitude: 137.41862584396472
sim_true_wheel_angular_velo:
- 1.5102686021541294
- 1.5102686021541294
sim_gnss_error_en:
- -0.14547957219751417
- 0.11822293506269478
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
