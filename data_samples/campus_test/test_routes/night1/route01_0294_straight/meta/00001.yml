ublox_latitude: 34.6943019
ublox_longitude: 137.4206586
wit_EKF_rpy:
- -0.1976769175201357
- 0.05295070197666498
- -163.69460100778613
whill_local_position_xyz:
- 39.47305259192568
- 49.87901862698363
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5667590757173742
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.222222222222223
sim_time: 73.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002664827318695547
- -0.0005796163910576811
- 0.004481144625796296
wit_linear_acceleration_xyz:
- -0.009103268752510482
- -0.027070812946150914
- 9.850211745753906
wit_magnetic_field_xyz:
- -22.995000535581525
- -2.9025418602391553
- -31.11159021544833
sim_true_position_xy:
- 61.01536359635189
- -75.80646924500331
sim_true_heading: -2.839512530486619
sim_true_latitude: 34.69431665682802
sim_true_longitude: 137.42066591496314
sim_true_wheel_angular_velo:
- 8.246383794469287
- 8.261662897565827
sim_gnss_error_en:
- -0.6660714564386457
- -1.6406436570897167
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
