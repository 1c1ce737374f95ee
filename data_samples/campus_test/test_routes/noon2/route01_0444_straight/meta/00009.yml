ublox_latitude: 34.6939606
ublox_longitude: 137.420657
wit_EKF_rpy:
- 0.16140921405019415
- -0.16306749822707
- 103.21596559284002
whill_local_position_xyz:
- 52.34958570526035
- 87.00069725574944
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.07787532141197413
whill_steering: -0.01
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.407407407407408
- 8.192592592592593
sim_time: 113.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0012325224941414535
- -0.002392152159251631
- -0.04194848669122317
wit_linear_acceleration_xyz:
- 0.01673474953872309
- -0.024648043785934534
- 9.783921816797942
wit_magnetic_field_xyz:
- 6.266174585421472
- -35.94904197887078
- -32.563016959666996
sim_true_position_xy:
- 59.84423777617734
- -114.84216822513336
sim_true_heading: 1.7939361386377257
sim_true_latitude: 34.69396477783093
sim_true_longitude: 137.42065313066053
sim_true_wheel_angular_velo:
- 8.351717659619291
- 8.2189254990104
sim_gnss_error_en:
- 0.35323858037220357
- -0.4675211192481957
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.99
sim_perturbation: ''
