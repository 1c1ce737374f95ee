ublox_latitude: 34.6948307
ublox_longitude: 137.4206704
wit_EKF_rpy:
- 0.21160353971397328
- 0.19899485498114347
- -72.7713993788176
whill_local_position_xyz:
- 25.552177921056906
- 88.4489225209799
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.06150182057880518
whill_steering: 0.0
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.214814814814815
- 8.274074074074074
sim_time: 96.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009068734919487976
- -0.00180872842677427
- -0.01984162444061531
wit_linear_acceleration_xyz:
- -0.01188653850594399
- 0.015559306538593687
- 9.820690332345722
wit_magnetic_field_xyz:
- 15.678538888937624
- 22.617390231309468
- -30.552605888008518
sim_true_position_xy:
- 61.87668756125946
- -19.829530974382898
sim_true_heading: -1.270125111002365
sim_true_latitude: 34.69482124903152
sim_true_longitude: 137.42067531945668
sim_true_wheel_angular_velo:
- 8.300472591512769
- 8.246354560258837
sim_gnss_error_en:
- -0.4531523511452012
- 1.0451465358290277
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 1.0
sim_perturbation: ''
