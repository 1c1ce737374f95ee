ublox_latitude: 34.6943109
ublox_longitude: 137.4206639
wit_EKF_rpy:
- 0.1092368777465071
- -0.00353304291808812
- -162.52111860817388
whill_local_position_xyz:
- 39.7540662017509
- 50.18214544261068
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5676957272603194
whill_steering: -0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.444444444444445
- 8.177777777777779
sim_time: 73.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00016404381598150088
- 0.0028651267346003076
- -0.02325608886585058
wit_linear_acceleration_xyz:
- 0.022829699605274964
- -0.010381379935965454
- 9.851515450887655
wit_magnetic_field_xyz:
- -23.51393329753214
- -2.9631363627268823
- -31.65121106566348
sim_true_position_xy:
- 60.996871883770126
- -75.71545348913213
sim_true_heading: -2.8328707479371484
sim_true_latitude: 34.69431747727141
sim_true_longitude: 137.42066571315314
sim_true_wheel_angular_velo:
- 8.296362146577714
- 8.222885076077024
sim_gnss_error_en:
- -0.16540038419346273
- -0.7276213711510151
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.03
- 0.99
sim_perturbation: ''
