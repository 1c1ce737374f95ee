ublox_latitude: 34.6944771
ublox_longitude: 137.4205742
wit_EKF_rpy:
- -0.06620295316888117
- 0.15751486662495168
- 18.72232925901135
whill_local_position_xyz:
- 7.471280107160446
- 54.11483150515689
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6273455736648996
whill_steering: 0.03
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.222222222222223
- 8.22962962962963
sim_time: 57.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0013564514012235403
- 0.004114074327230736
- 0.01563890983883151
wit_linear_acceleration_xyz:
- 0.006370950720011922
- 0.0058339183944309545
- 9.807492075876041
wit_magnetic_field_xyz:
- 41.06681095216738
- -10.713826094305993
- -32.21166670997751
sim_true_position_xy:
- 52.38925950944386
- -57.71474922769742
sim_true_heading: 0.29069624808830685
sim_true_latitude: 34.694479741289285
sim_true_longitude: 137.420571771734
sim_true_wheel_angular_velo:
- 8.219388621429571
- 8.267556675025368
sim_gnss_error_en:
- 0.22136697592912052
- -0.29140826243161383
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.98
sim_perturbation: ''
