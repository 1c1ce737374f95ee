ublox_latitude: 34.6946833
ublox_longitude: 137.420528
wit_EKF_rpy:
- 0.23278567166820152
- 0.18216538808578633
- -164.8221551016522
whill_local_position_xyz:
- 38.807704833286074
- 6.445655035458042
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4881222073196672
whill_steering: 0.03
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.333333333333334
- 8.14074074074074
sim_time: 40.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.004023248457203114
- -0.00215981496333201
- -0.04352913214621903
wit_linear_acceleration_xyz:
- 0.0022094630072858803
- -0.01544037081328142
- 9.789157554730775
wit_magnetic_field_xyz:
- -23.752725715407443
- -4.050501241774833
- -31.128410098446214
sim_true_position_xy:
- 48.386889995980596
- -34.334476997347494
sim_true_heading: -2.903244192271963
sim_true_latitude: 34.69469049799837
sim_true_longitude: 137.42052809156667
sim_true_wheel_angular_velo:
- 8.331278740987576
- 8.193126706939038
sim_gnss_error_en:
- -0.012437713220543156
- -0.7954570018883308
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 1.0
sim_perturbation: ''
