ublox_latitude: 34.6939746
ublox_longitude: 137.420682
wit_EKF_rpy:
- -0.12413945923213895
- -0.38901819472740573
- 107.00975950981059
whill_local_position_xyz:
- 51.29980021782866
- 86.48495371885977
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- -0.057931206744728986
whill_steering: 0.02
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.081481481481482
- 8.311111111111112
sim_time: 113.0
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00210128582942385
- -0.0017480388964619537
- 0.05306764681236432
wit_linear_acceleration_xyz:
- 0.02199986396062773
- 0.04466422432771474
- 9.78594590304403
wit_magnetic_field_xyz:
- 4.03879310710085
- -35.87322494079328
- -31.264659490534054
sim_true_position_xy:
- 62.452495331240605
- -114.11659504101783
sim_true_heading: 1.8498470195992605
sim_true_latitude: 34.69397131820149
sim_true_longitude: 137.42068159682958
sim_true_wheel_angular_velo:
- 8.127636185569255
- 8.296652659832128
sim_gnss_error_en:
- 0.032982052920719485
- 0.3609086503847761
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.98
sim_perturbation: ''
