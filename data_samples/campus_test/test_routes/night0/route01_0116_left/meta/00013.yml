ublox_latitude: 34.6947566
ublox_longitude: 137.4205255
wit_EKF_rpy:
- 0.16436285216052102
- 0.1578213846529504
- 134.73794189958457
whill_local_position_xyz:
- 37.61105055305523
- 0.32374988812119315
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.44074749953053516
whill_steering: 0.4
whill_throttle: 0.81
whill_LR_wheel_angular_velo:
- 6.192592592592593
- 7.362962962962963
sim_time: 32.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00056819467042454
- -6.138769290221606e-05
- 0.3320557796317514
wit_linear_acceleration_xyz:
- -0.015994692708811358
- 0.36440229953465014
- 9.840477857805876
wit_magnetic_field_xyz:
- -10.929699750458724
- -31.36454896138331
- -31.32008744377946
sim_true_position_xy:
- 47.898179498517926
- -27.89983003284262
sim_true_heading: 2.3249022269151567
sim_true_latitude: 34.69474850178226
sim_true_longitude: 137.4205227581748
sim_true_wheel_angular_velo:
- 6.212180087533936
- 7.274235456112055
sim_gnss_error_en:
- 0.24691511667430283
- 0.9015325147231985
sim_target_speed: 1.0163987438866593
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.4
- 0.81
sim_perturbation: ''
