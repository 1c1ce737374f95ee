ublox_latitude: 34.6939661
ublox_longitude: 137.4206243
wit_EKF_rpy:
- 0.040598205339161114
- 0.030880590751474108
- 100.9431807026872
whill_local_position_xyz:
- 56.51781935399889
- 85.99624632615473
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.16096452056164232
whill_steering: 0.07
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.177777777777779
- 8.318518518518518
sim_time: 117.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0028825619872301783
- -0.0005298140736023096
- 0.022139644093167883
wit_linear_acceleration_xyz:
- 0.005834343193224644
- 0.034807288725046466
- 9.790500072539599
wit_magnetic_field_xyz:
- 7.1388327806841
- -35.592452617622726
- -30.83449850541585
sim_true_position_xy:
- 57.367688320583184
- -115.38466228016195
sim_true_heading: 1.7485940591070843
sim_true_latitude: 34.693959887774525
sim_true_longitude: 137.4206261019499
sim_true_wheel_angular_velo:
- 8.20112644258727
- 8.283492039475089
sim_gnss_error_en:
- -0.16944001322486735
- 0.6862005452502913
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.07
- 1.0
sim_perturbation: ''
