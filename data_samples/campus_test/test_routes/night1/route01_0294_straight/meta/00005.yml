ublox_latitude: 34.6942949
ublox_longitude: 137.4206655
wit_EKF_rpy:
- -0.02428601241184552
- 0.10154212715063587
- -163.93451122753012
whill_local_position_xyz:
- 39.478970197955725
- 51.113281039954366
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.562751643460876
whill_steering: -0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.251851851851852
- 8.185185185185185
sim_time: 74.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.002766705591794944
- -0.0013694176527354537
- -0.010292064579172063
wit_linear_acceleration_xyz:
- 0.004757407501963618
- -0.015480593659937314
- 9.854619594784237
wit_magnetic_field_xyz:
- -22.49691380151907
- -3.365159075244497
- -30.286616927617708
sim_true_position_xy:
- 61.38236753698417
- -76.98709423290384
sim_true_heading: -2.8434741945819186
sim_true_latitude: 34.6943060143117
sim_true_longitude: 137.42066992031795
sim_true_wheel_angular_velo:
- 8.247169054294314
- 8.216910365899109
sim_gnss_error_en:
- -0.40857943494924226
- -1.2293624569190613
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.01
- 1.0
sim_perturbation: ''
