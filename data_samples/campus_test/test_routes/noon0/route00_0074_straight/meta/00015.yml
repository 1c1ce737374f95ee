ublox_latitude: 34.6941298
ublox_longitude: 137.4207075
wit_EKF_rpy:
- 0.08481820315389546
- 0.010117013519365232
- 17.14289266008279
whill_local_position_xyz:
- 9.969952164187287
- 13.637334145080557
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6215612636346843
whill_steering: 0.0
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.355555555555556
- 8.251851851851852
sim_time: 22.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016692219274913268
- -0.0006150861714059431
- -0.027222968347958294
wit_linear_acceleration_xyz:
- 0.020489807370031803
- -0.019682230507233018
- 9.811190764186295
wit_magnetic_field_xyz:
- 40.61670485671016
- -10.500408507890294
- -31.944686389389634
sim_true_position_xy:
- 64.25402710759579
- -96.65447005488774
sim_true_heading: 0.28140615258597546
sim_true_latitude: 34.694128726730945
sim_true_longitude: 137.42070125979512
sim_true_wheel_angular_velo:
- 8.361684883833362
- 8.27273344677497
sim_gnss_error_en:
- 0.5691743382148876
- 0.11473374680169066
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.99
sim_perturbation: ''
