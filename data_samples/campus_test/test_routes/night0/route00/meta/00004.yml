ublox_latitude: 34.6957933
ublox_longitude: 137.4186249
wit_EKF_rpy:
- -0.14351435516484104
- 0.24218803699915853
- 113.62390408955463
whill_local_position_xyz:
- 0.2759444431358865
- 1.6069611572052774e-05
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.00011365270156449923
whill_steering: 0.0
whill_throttle: 0.84
whill_LR_wheel_angular_velo:
- 4.037037037037037
- 4.103703703703704
sim_time: 1.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0004158722074019875
- 0.004388650700132901
- 0.00032079253361252003
wit_linear_acceleration_xyz:
- 0.6584539801911952
- -0.024607615955005366
- 9.828685081046839
wit_magnetic_field_xyz:
- -0.5215804574047097
- -35.3617708793838
- -31.177309177113738
sim_true_position_xy:
- -126.09841537127049
- 87.68293855372904
sim_true_heading: 1.9779921586984184
sim_true_latitude: 34.6957903914021
sim_true_longitude: 137.4186237513768
sim_true_wheel_angular_velo:
- 4.051301269324542
- 4.051301269324542
sim_gnss_error_en:
- 0.10330629079902633
- 0.3259347678257501
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
