ublox_latitude: 34.6957935
ublox_longitude: 137.4186211
wit_EKF_rpy:
- -0.07260765070995796
- -0.1896450260447872
- 113.46581609867857
whill_local_position_xyz:
- 0.27519426504427114
- -0.0002398512023612039
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.0024941799022747515
whill_steering: -0.02
whill_throttle: 0.85
whill_LR_wheel_angular_velo:
- 4.051851851851852
- 4.051851851851852
sim_time: 1.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001324536303543036
- 0.0021972345358631136
- -0.011129310322742789
wit_linear_acceleration_xyz:
- 0.6770312261462451
- -0.01881573542136642
- 9.845113161251762
wit_magnetic_field_xyz:
- -0.18462107524839594
- -35.058644454621835
- -32.69020349296158
sim_true_position_xy:
- -126.09848165412463
- 87.6830925070996
sim_true_heading: 1.9759291256661742
sim_true_latitude: 34.69579039278987
sim_true_longitude: 137.4186237506533
sim_true_wheel_angular_velo:
- 4.065799847905222
- 4.036802690743864
sim_gnss_error_en:
- -0.23891192085662888
- 0.3454179887224529
sim_target_speed: 1.0996770923730597
sim_obstacle: ''
sim_collision: false
sim_off_road: false
