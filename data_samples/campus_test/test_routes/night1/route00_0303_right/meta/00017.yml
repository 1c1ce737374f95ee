ublox_latitude: 34.6947374
ublox_longitude: 137.4204874
wit_EKF_rpy:
- -0.037895918227097966
- 0.2483210360745543
- -22.370452314820096
whill_local_position_xyz:
- 7.125025269803837
- 85.15680591436096
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.9492680572529828
whill_steering: -0.2
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.592592592592593
- 7.896296296296296
sim_time: 80.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0008512083050302579
- 0.002120907298926026
- -0.2429420571981286
wit_linear_acceleration_xyz:
- -0.020247195134023663
- -0.30585937548566144
- 9.799019219255756
wit_magnetic_field_xyz:
- 38.721710760327944
- 8.936382287675166
- -32.4132668937452
sim_true_position_xy:
- 44.40016456875089
- -28.003458356919186
sim_true_heading: -0.37616678482808696
sim_true_latitude: 34.69474756780448
sim_true_longitude: 137.42048458102113
sim_true_wheel_angular_velo:
- 8.61409362195425
- 7.845531184437522
sim_gnss_error_en:
- 0.26251814852038025
- -1.1237601437443423
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.2
- 1.0
sim_perturbation: ''
