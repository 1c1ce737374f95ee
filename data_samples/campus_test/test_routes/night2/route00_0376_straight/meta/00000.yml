ublox_latitude: 34.6948021
ublox_longitude: 137.4206218
wit_EKF_rpy:
- 0.06865310840492224
- 0.4226993956339285
- -70.91145772749597
whill_local_position_xyz:
- 20.454193470658886
- 88.54172314783281
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10556390545508963
whill_steering: 0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.133333333333333
- 8.155555555555555
sim_time: 94.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010899443126613528
- -0.0027791440674445386
- 0.042780415698812316
wit_linear_acceleration_xyz:
- -0.02785263064149157
- 0.06296029670918275
- 9.799491531258763
wit_magnetic_field_xyz:
- 17.016782332722013
- 22.730783835159404
- -31.294208585030862
sim_true_position_xy:
- 57.189288207836235
- -21.40879279929502
sim_true_heading: -1.2353399931469635
sim_true_latitude: 34.694807013383574
sim_true_longitude: 137.42062416127868
sim_true_wheel_angular_velo:
- 8.075544423932913
- 8.20923909745012
sim_gnss_error_en:
- -0.21388136907188257
- -0.5439509042038582
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.97
sim_perturbation: ''
