ublox_latitude: 34.6957788
ublox_longitude: 137.4186089
wit_EKF_rpy:
- -0.03989439136008538
- 0.17175791136197738
- 114.20481372843506
whill_local_position_xyz:
- 1.3717356799422824
- 0.009982510767321484
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.011844569932064022
whill_steering: -0.01
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 6.740740740740741
- 6.651851851851852
sim_time: 2.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007050860160767301
- -0.003712910264090829
- 0.005408560020070434
wit_linear_acceleration_xyz:
- 0.07064950968350152
- -0.0020121137661631497
- 9.79083736758527
wit_magnetic_field_xyz:
- 0.04060807642795611
- -35.756093731733735
- -32.36294115639706
sim_true_position_xy:
- -127.09233598909702
- 87.24387304681095
sim_true_heading: 1.989818565017634
sim_true_latitude: 34.695786433416885
sim_true_longitude: 137.41861290371025
sim_true_wheel_angular_velo:
- 6.691975119383434
- 6.7089009523476175
sim_gnss_error_en:
- -0.3624381624842006
- -0.843184741613089
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
