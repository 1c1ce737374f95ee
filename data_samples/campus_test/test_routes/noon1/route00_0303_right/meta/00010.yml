ublox_latitude: 34.6947304
ublox_longitude: 137.4204971
wit_EKF_rpy:
- 0.34118774884653325
- 0.19342766388853067
- 5.032836758241295
whill_local_position_xyz:
- 6.988827727133257
- 82.53824809118426
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.4074971717895735
whill_steering: -0.29
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.555555555555555
- 7.807407407407408
sim_time: 78.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001130085439278682
- -0.00032405902247105043
- -0.22660583543967425
wit_linear_acceleration_xyz:
- -0.0442619349359888
- -0.22131257734482662
- 9.819492011168736
wit_magnetic_field_xyz:
- 41.746038712576265
- -4.418857458160195
- -31.937060000296857
sim_true_position_xy:
- 44.078243804751956
- -30.41203285601439
sim_true_heading: 0.09791940283597222
sim_true_latitude: 34.69472585623427
sim_true_longitude: 137.4204810674695
sim_true_wheel_angular_velo:
- 8.584981725308715
- 7.847959620250346
sim_gnss_error_en:
- 1.4704841436920095
- 0.5058943970361531
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.29
- 0.99
sim_perturbation: ''
