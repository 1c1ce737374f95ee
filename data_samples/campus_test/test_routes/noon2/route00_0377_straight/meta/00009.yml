ublox_latitude: 34.6948282
ublox_longitude: 137.4206929
wit_EKF_rpy:
- 0.03820660820987577
- 0.045944677220286174
- -73.38309147900826
whill_local_position_xyz:
- 24.907525532694166
- 89.47714537909361
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.10605111404142635
whill_steering: -0.01
whill_throttle: 0.97
whill_LR_wheel_angular_velo:
- 8.05925925925926
- 8.014814814814816
sim_time: 96.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.00061109128082499
- -0.002924351417367023
- -0.012010634690276169
wit_linear_acceleration_xyz:
- -0.018962052528521307
- -0.006524549603154253
- 9.790592495384889
wit_magnetic_field_xyz:
- 14.922175975617446
- 22.73337976632374
- -31.878843794028715
sim_true_position_xy:
- 62.08115277192399
- -19.765053452041396
sim_true_heading: -1.2601134141879142
sim_true_latitude: 34.694821830238084
sim_true_longitude: 137.42067755098583
sim_true_wheel_angular_velo:
- 8.049474226370407
- 8.021960478772733
sim_gnss_error_en:
- 1.4101508376275358
- 0.7073957651645174
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 0.97
sim_perturbation: ''
