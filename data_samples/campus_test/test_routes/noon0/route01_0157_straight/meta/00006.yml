ublox_latitude: 34.6946798
ublox_longitude: 137.4205272
wit_EKF_rpy:
- 0.011912427384670087
- 0.014049706827478792
- -165.2530670830828
whill_local_position_xyz:
- 38.834537970496235
- 6.7535149198372135
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4805244853471655
whill_steering: 0.05
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.28888888888889
- 8.192592592592593
sim_time: 40.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002660311292935295
- -0.002354803647323635
- -0.019742823657707062
wit_linear_acceleration_xyz:
- -0.00239990639895607
- -0.023800178306700757
- 9.78700152587499
wit_magnetic_field_xyz:
- -22.934922668577535
- -4.111862433193158
- -31.490350867018673
sim_true_position_xy:
- 48.45887320642601
- -34.63633055187015
sim_true_heading: -2.9107047234394003
sim_true_latitude: 34.69468777700008
sim_true_longitude: 137.42052887716972
sim_true_wheel_angular_velo:
- 8.315622412830134
- 8.257259878341259
sim_gnss_error_en:
- -0.15562603814883624
- -0.8820971366130078
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.05
- 1.0
sim_perturbation: ''
