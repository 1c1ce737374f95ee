ublox_latitude: 34.6957668
ublox_longitude: 137.4185852
wit_EKF_rpy:
- 0.1639488403156097
- 0.058927360157369886
- 126.16369705716106
whill_local_position_xyz:
- 4.564338726275001
- 0.17084716341619863
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.21398400951491198
whill_steering: 0.33
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.711111111111111
- 7.496296296296297
sim_time: 5.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00274506966986572
- -0.0005598395910035024
- 0.23828459835043164
wit_linear_acceleration_xyz:
- 0.023210449713286122
- 0.28067677669128144
- 9.842557470842207
wit_magnetic_field_xyz:
- -6.23450665726983
- -34.22740482935836
- -31.05975086543791
sim_true_position_xy:
- -129.9649177179597
- 85.83076926154747
sim_true_heading: 2.1914167534285323
sim_true_latitude: 34.695773694933756
sim_true_longitude: 137.4185815523325
sim_true_wheel_angular_velo:
- 6.731258783818829
- 7.499660945258218
sim_gnss_error_en:
- 0.3368122847156099
- -0.7702582470436001
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
