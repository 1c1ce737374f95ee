ublox_latitude: 34.6957862
ublox_longitude: 137.4185995
wit_EKF_rpy:
- -0.15560496689920225
- 0.2401268099411757
- 113.1381295464145
whill_local_position_xyz:
- 2.431407203109367
- -0.024657920086117936
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.013159797014871036
whill_steering: 0.04
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 7.066666666666667
- 7.125925925925926
sim_time: 3.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0016780366990781336
- 0.0010161242061463916
- 0.0025152427187175802
wit_linear_acceleration_xyz:
- 0.01433176397560517
- -0.0219805043580167
- 9.836164209932823
wit_magnetic_field_xyz:
- 0.4490232509372097
- -35.89680955658621
- -33.27356616954173
sim_true_position_xy:
- -128.0750191954638
- 86.85546111342698
sim_true_heading: 1.9659458145057878
sim_true_latitude: 34.69578293203793
sim_true_longitude: 137.41860217868316
sim_true_wheel_angular_velo:
- 7.076920174928258
- 7.087834010622307
sim_gnss_error_en:
- -0.24289406193089857
- 0.36256552726754704
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
