ublox_latitude: 34.6946629
ublox_longitude: 137.4205503
wit_EKF_rpy:
- 0.05217189472139066
- 0.06859377326488907
- -159.07707618815058
whill_local_position_xyz:
- 39.26701682441647
- 10.5657550849689
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6101101629311163
whill_steering: -0.09
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.185185185185185
- 8.237037037037037
sim_time: 41.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0004380140056682055
- -0.00020406723823881664
- -0.014344961580807851
wit_linear_acceleration_xyz:
- -0.011760147881527742
- -0.011138271720616499
- 9.823140013108047
wit_magnetic_field_xyz:
- -22.811626250318813
- -1.1635346772156765
- -30.633244262895552
sim_true_position_xy:
- 49.4720040679957
- -38.09018992017656
sim_true_heading: -2.7885046962099933
sim_true_latitude: 34.6946566428683
sim_true_longitude: 137.42053993421558
sim_true_wheel_angular_velo:
- 8.200885834981316
- 8.144123155269101
sim_gnss_error_en:
- 0.9501457235708384
- 0.6945612823181484
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.09
- 0.98
sim_perturbation: ''
