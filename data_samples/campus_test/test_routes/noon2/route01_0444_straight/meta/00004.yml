ublox_latitude: 34.6939647
ublox_longitude: 137.4206779
wit_EKF_rpy:
- 0.008632501927619966
- -0.2520043167122109
- 107.03001940982918
whill_local_position_xyz:
- 50.79378717680047
- 87.07129066856557
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.014488656666674945
whill_steering: -0.08
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.355555555555556
- 8.192592592592593
sim_time: 112.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005336434157045824
- -0.0038580843404686783
- -0.0298658494188278
wit_linear_acceleration_xyz:
- 0.009603500936882548
- -0.03547257236902951
- 9.76206887991591
wit_magnetic_field_xyz:
- 3.9588599003885756
- -35.8715203571443
- -32.14853733906622
sim_true_position_xy:
- 61.34865757622468
- -114.44872509678069
sim_true_heading: 1.8575985122471828
sim_true_latitude: 34.69396832435193
sim_true_longitude: 137.42066954969175
sim_true_wheel_angular_velo:
- 8.32440998565118
- 8.225418499125169
sim_gnss_error_en:
- 0.7683082229312526
- -0.39892396154980503
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.08
- 1.0
sim_perturbation: ''
