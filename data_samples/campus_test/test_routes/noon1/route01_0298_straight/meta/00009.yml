ublox_latitude: 34.6942992
ublox_longitude: 137.4206676
wit_EKF_rpy:
- -0.10481104636933272
- -0.2824265860919286
- -163.13442913575045
whill_local_position_xyz:
- 39.37713436229715
- 51.53435205265826
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5684565259049859
whill_steering: -0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.266666666666667
- 8.311111111111112
sim_time: 76.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0019961326913798764
- 0.0015215851412941738
- -0.015613060201636561
wit_linear_acceleration_xyz:
- -0.007153541239585059
- -0.040579763124104835
- 9.819203204116384
wit_magnetic_field_xyz:
- -22.439427017146446
- -2.9442746324300857
- -31.16114860843982
sim_true_position_xy:
- 61.399790189338155
- -77.07005220158419
sim_true_heading: -2.842740725461375
sim_true_latitude: 34.69430526650358
sim_true_longitude: 137.42067011046083
sim_true_wheel_angular_velo:
- 8.301943659212755
- 8.241106468841187
sim_gnss_error_en:
- -0.2317246702472649
- -0.6733556519978935
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.02
- 0.99
sim_perturbation: ''
