ublox_latitude: 34.6957635
ublox_longitude: 137.4185849
wit_EKF_rpy:
- -0.13022514056887
- 0.10188450955535275
- 128.84020287669293
whill_local_position_xyz:
- 4.805978405669983
- 0.21222671474557156
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.2686124103749998
whill_steering: 0.38
whill_throttle: 0.86
whill_LR_wheel_angular_velo:
- 6.718518518518518
- 7.622222222222223
sim_time: 5.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0009690560229380909
- 0.0014677296787895967
- 0.2768783205855501
wit_linear_acceleration_xyz:
- -0.006327131448591768
- 0.2722522397623432
- 9.806535569870729
wit_magnetic_field_xyz:
- -8.452382061773122
- -33.34298165856696
- -32.314392111756796
sim_true_position_xy:
- -130.17611208484456
- 85.69068308544419
sim_true_heading: 2.2469790045283045
sim_true_latitude: 34.695772432129985
sim_true_longitude: 137.4185792473616
sim_true_wheel_angular_velo:
- 6.7425062996961405
- 7.627909788603392
sim_gnss_error_en:
- 0.5223539039881185
- -0.9862771195964904
sim_target_speed: 1.0896483224259577
sim_obstacle: ''
sim_collision: false
sim_off_road: false
