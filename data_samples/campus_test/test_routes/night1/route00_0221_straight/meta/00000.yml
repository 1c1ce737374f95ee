ublox_latitude: 34.694471
ublox_longitude: 137.4205689
wit_EKF_rpy:
- 0.07129220382964442
- -0.032732159676847596
- 15.332036053782593
whill_local_position_xyz:
- 7.715542335898089
- 54.708416348541554
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6137653243755576
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.244444444444445
- 8.333333333333334
sim_time: 55.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0014369941041281102
- 0.002847443046444905
- 0.015999036802690044
wit_linear_acceleration_xyz:
- 0.0056178208170317035
- 0.032954291628332515
- 9.833666396156767
wit_magnetic_field_xyz:
- 41.3334283260236
- -9.281105253170093
- -32.68711973156489
sim_true_position_xy:
- 52.285866429771474
- -57.37825622280068
sim_true_heading: 0.28347838567161343
sim_true_latitude: 34.69448277453954
sim_true_longitude: 137.42057064333193
sim_true_wheel_angular_velo:
- 8.248747629674053
- 8.3087442828256
sim_gnss_error_en:
- -0.16134066004547776
- -1.3097390668781876
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
