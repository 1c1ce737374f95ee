ublox_latitude: 34.6957608
ublox_longitude: 137.4185847
wit_EKF_rpy:
- 0.1717781924428715
- 0.16878425643171754
- 133.71160139074047
whill_local_position_xyz:
- 5.077458426755098
- 0.31796174990689025
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.34881602264737255
whill_steering: 0.36
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.666666666666667
- 7.622222222222223
sim_time: 5.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0019899586550664898
- -0.0011204434802783952
- 0.2941522434368937
wit_linear_acceleration_xyz:
- 0.004372059385677306
- 0.3427673611103312
- 9.831168759651943
wit_magnetic_field_xyz:
- -11.440037654037672
- -33.23642189736368
- -30.652983712394853
sim_true_position_xy:
- -130.37852798589674
- 85.49223925296812
sim_true_heading: 2.3263831347438
sim_true_latitude: 34.69577064327467
sim_true_longitude: 137.4185770382087
sim_true_wheel_angular_velo:
- 6.67345488498608
- 7.615369679410717
sim_gnss_error_en:
- 0.7064109086985779
- -1.0920610434469586
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
