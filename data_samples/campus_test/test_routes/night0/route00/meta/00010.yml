ublox_latitude: 34.6957906
ublox_longitude: 137.4186113
wit_EKF_rpy:
- -0.13479244243097224
- -0.05189056136967459
- 113.310722320551
whill_local_position_xyz:
- 1.617634074387272
- -0.002811935096165999
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.004502807714601873
whill_steering: -0.01
whill_throttle: 0.84
whill_LR_wheel_angular_velo:
- 6.681481481481482
- 6.740740740740741
sim_time: 2.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0008214689672516469
- 0.003941058275159295
- -0.0019232129888249777
wit_linear_acceleration_xyz:
- 0.0311460849522545
- -0.025704258509006317
- 9.853393433767428
wit_magnetic_field_xyz:
- -0.3726457178026144
- -35.73524784495027
- -31.570366609760296
sim_true_position_xy:
- -127.32009844533685
- 87.15875470368435
sim_true_heading: 1.9739641006509148
sim_true_latitude: 34.69578566610744
sim_true_longitude: 137.4186104179048
sim_true_wheel_angular_velo:
- 6.713431097999125
- 6.708247407585812
sim_gnss_error_en:
- 0.07894425722970182
- 0.5425952181088552
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
