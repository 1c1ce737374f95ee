ublox_latitude: 34.6941316
ublox_longitude: 137.4207094
wit_EKF_rpy:
- -0.07455696745210481
- -0.10363983929294085
- 19.305853085576626
whill_local_position_xyz:
- 9.998056920273019
- 15.140972446199383
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6222267180158365
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.200000000000001
- 8.311111111111112
sim_time: 23.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014042123415384795
- -0.0017289297837819813
- 0.038441421562730116
wit_linear_acceleration_xyz:
- -0.004452451114098227
- 0.03387039391032229
- 9.823740773124282
wit_magnetic_field_xyz:
- 41.42103916946754
- -11.227132335504079
- -31.9121996898021
sim_true_position_xy:
- 63.89760968200121
- -95.21280420102492
sim_true_heading: 0.28558874159073167
sim_true_latitude: 34.69414172234572
sim_true_longitude: 137.42069737001236
sim_true_wheel_angular_velo:
- 8.1976264884984
- 8.313034576747995
sim_gnss_error_en:
- 1.098737677496055
- -1.120368672665872
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
