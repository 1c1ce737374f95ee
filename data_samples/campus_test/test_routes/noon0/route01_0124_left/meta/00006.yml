ublox_latitude: 34.6947481
ublox_longitude: 137.4205365
wit_EKF_rpy:
- 0.13075827415206628
- 0.33939834328371654
- 111.63602663142873
whill_local_position_xyz:
- 35.553382669470665
- -0.10787407426160958
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.032269168790699965
whill_steering: 0.23
whill_throttle: 0.79
whill_LR_wheel_angular_velo:
- 6.511111111111111
- 6.8
sim_time: 32.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0024921594899795195
- -0.0015188916889792886
- 0.10469828469183458
wit_linear_acceleration_xyz:
- -0.013405233821364684
- 0.12564341254504297
- 9.765796081918278
wit_magnetic_field_xyz:
- 0.9834746116981312
- -35.353337820136204
- -32.68747605249617
sim_true_position_xy:
- 49.41866405953026
- -27.066168289141043
sim_true_heading: 1.9228230995776485
sim_true_latitude: 34.69475601657695
sim_true_longitude: 137.42053935271088
sim_true_wheel_angular_velo:
- 6.502575609274962
- 6.842386323653018
sim_gnss_error_en:
- -0.26243378164030196
- -0.8809779012161013
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.23
- 0.79
sim_perturbation: ''
