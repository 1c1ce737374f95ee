ublox_latitude: 34.6957875
ublox_longitude: 137.4186342
wit_EKF_rpy:
- -0.21435068474987792
- 0.04999139717657577
- 113.86393483076085
whill_local_position_xyz:
- 0.01361111109794038
- 5.611257120137375e-07
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 2.1319753427753455e-05
whill_steering: 0.01
whill_throttle: 0.4
whill_LR_wheel_angular_velo:
- 0.5703703703703704
- 0.5555555555555556
sim_time: 0.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0023468523460328707
- 0.0033158650120347147
- 0.0019940058888519023
wit_linear_acceleration_xyz:
- 0.26922273129241076
- -0.03660008395316636
- 9.804977061105001
wit_magnetic_field_xyz:
- -1.2519240199955326
- -36.42509232622435
- -32.39428636099099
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
- 0.7311448132073437
- -0.4247175154952826
sim_target_speed: 1.1216743821221953
sim_obstacle: ''
sim_collision: false
sim_off_road: false
