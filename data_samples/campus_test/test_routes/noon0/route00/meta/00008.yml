ublox_latitude: 34.6957775
ublox_longitude: 137.4186257
wit_EKF_rpy:
- 0.13199407710527675
- 0.2274792184746191
- 114.21369450779115
whill_local_position_xyz:
- 1.1285768965473382
- 0.0033809495639109738
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.005974919673310515
whill_steering: 0.01
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.548148148148148
- 6.5851851851851855
sim_time: 2.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0013665417780739987
- -0.00046693896924673454
- 0.008313629530150827
wit_linear_acceleration_xyz:
- 0.1278117953048085
- 0.02966535206139506
- 9.78639962256954
wit_magnetic_field_xyz:
- -0.9562990803481256
- -36.12253659081675
- -31.246216037620663
sim_true_position_xy:
- -126.87319942255839
- 87.34523703783229
sim_true_heading: 1.9838461453909186
sim_true_latitude: 34.69578734716813
sim_true_longitude: 137.4186152953697
sim_true_wheel_angular_velo:
- 6.559058347529175
- 6.581170418502506
sim_gnss_error_en:
- 0.9496291945732239
- -1.0950746839919492
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
