ublox_latitude: 34.6948329
ublox_longitude: 137.4207136
wit_EKF_rpy:
- 0.09724479977842625
- 0.25854105495905444
- -74.0669307681693
whill_local_position_xyz:
- 27.026138244730998
- 89.69019567784589
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.09734775022671835
whill_steering: 0.01
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.155555555555555
- 8.155555555555555
sim_time: 98.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0011168721760766401
- -0.0029599128794702196
- -0.004094864192317787
wit_linear_acceleration_xyz:
- -0.04411219033985808
- 0.012997306910100228
- 9.775706753074566
wit_magnetic_field_xyz:
- 14.840872380517325
- 22.51246456067023
- -31.588146512465727
sim_true_position_xy:
- 64.11020274542967
- -19.12744909986673
sim_true_heading: -1.269570674036386
sim_true_latitude: 34.69482757766211
sim_true_longitude: 137.42069969599686
sim_true_wheel_angular_velo:
- 8.155584628197829
- 8.15184293312533
sim_gnss_error_en:
- 1.2745380521701375
- 0.5856220689428328
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 0.98
sim_perturbation: ''
