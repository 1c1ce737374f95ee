ublox_latitude: 34.6948357
ublox_longitude: 137.4207006
wit_EKF_rpy:
- 0.224563671582157
- -0.015448002898584666
- -71.93499841264898
whill_local_position_xyz:
- 28.632477715276185
- 88.63918627024303
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.07572617834783502
whill_steering: 0.01
whill_throttle: 0.96
whill_LR_wheel_angular_velo:
- 8.066666666666666
- 8.237037037037037
sim_time: 99.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0010543072670867993
- -0.00035034723854959326
- 0.014922245744687665
wit_linear_acceleration_xyz:
- -0.019574248868117004
- 0.06054821588228452
- 9.821109529058214
wit_magnetic_field_xyz:
- 15.248415614830138
- 22.24137536953549
- -30.536592459247775
sim_true_position_xy:
- 64.83815484529477
- -18.91069990476693
sim_true_heading: -1.2558955306001602
sim_true_latitude: 34.69482953145587
sim_true_longitude: 137.4207076408514
sim_true_wheel_angular_velo:
- 8.166921847364712
- 8.223579387299004
sim_gnss_error_en:
- -0.648862296583911
- 0.6804889063317827
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.96
sim_perturbation: ''
