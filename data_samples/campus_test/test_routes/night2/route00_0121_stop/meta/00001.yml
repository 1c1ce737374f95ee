ublox_latitude: 34.6942039
ublox_longitude: 137.4206647
wit_EKF_rpy:
- 0.16534865138462163
- 0.041705701617958724
- 15.88080286283606
whill_local_position_xyz:
- 9.398962595272218
- 23.67582228395264
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.6324409695161732
whill_steering: 0.0
whill_throttle: 0.12
whill_LR_wheel_angular_velo:
- 5.007407407407408
- 4.9259259259259265
sim_time: 30.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.0005621003729626521
- -0.003307353808926273
- 0.0007220561696617053
wit_linear_acceleration_xyz:
- -0.42936718467017654
- 0.027483383070301223
- 9.815790171682254
wit_magnetic_field_xyz:
- 41.29582635286878
- -9.677930543679976
- -32.508716000480746
sim_true_position_xy:
- 61.33536989617385
- -87.03196014084622
sim_true_heading: 0.2949444658502385
sim_true_latitude: 34.694215466993505
sim_true_longitude: 137.4206694066619
sim_true_wheel_angular_velo:
- 4.969697551849464
- 4.968541777381595
sim_gnss_error_en:
- -0.43321527323419196
- -1.2841946148402075
sim_target_speed: 0.0
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.0
- 0.12
sim_perturbation: ''
