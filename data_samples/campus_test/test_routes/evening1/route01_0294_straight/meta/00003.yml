ublox_latitude: 34.6943042
ublox_longitude: 137.4206689
wit_EKF_rpy:
- 0.11936742790195254
- 0.1754265218811492
- -163.2273348589589
whill_local_position_xyz:
- 39.75979884656588
- 50.804865074348676
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5553857294842548
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.437037037037037
- 8.177777777777779
sim_time: 74.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0007385101592657614
- 0.0029693571807978443
- -0.024916353779097844
wit_linear_acceleration_xyz:
- -0.007890849382393064
- -0.010734932384108194
- 9.835130725367904
wit_magnetic_field_xyz:
- -23.09792438177814
- -2.8385160448259867
- -31.231167570881066
sim_true_position_xy:
- 61.18144083462456
- -76.30654340881142
sim_true_heading: -2.8450275845268367
sim_true_latitude: 34.69431214900526
sim_true_longitude: 137.42066772747557
sim_true_wheel_angular_velo:
- 8.291836041920085
- 8.216528766564402
sim_gnss_error_en:
- 0.10633965677515703
- -0.8838539029663702
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
