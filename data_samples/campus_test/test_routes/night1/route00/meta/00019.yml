ublox_latitude: 34.695783
ublox_longitude: 137.4185836
wit_EKF_rpy:
- 0.18431633718495344
- 0.07401007359971713
- 119.66786681160981
whill_local_position_xyz:
- 4.046994368081495
- 0.00996428815750696
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.1033337696168016
whill_steering: 0.32
whill_throttle: 0.87
whill_LR_wheel_angular_velo:
- 6.903703703703704
- 7.548148148148148
sim_time: 4.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001077093199745138
- 0.002216316175817935
- 0.1802068688102184
wit_linear_acceleration_xyz:
- 0.020635412767313024
- 0.22809282612992499
- 9.830190033604328
wit_magnetic_field_xyz:
- -3.0421777327855732
- -34.909390552845544
- -32.68155367754226
sim_true_position_xy:
- -129.54138216590167
- 86.18326344407377
sim_true_heading: 2.0826822827280944
sim_true_latitude: 34.695776872470994
sim_true_longitude: 137.41858617477988
sim_true_wheel_angular_velo:
- 6.910148601085263
- 7.49846793959369
sim_gnss_error_en:
- -0.23260429941323862
- 0.6805298844146036
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
