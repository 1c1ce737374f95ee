ublox_latitude: 34.6948362
ublox_longitude: 137.4206837
wit_EKF_rpy:
- 0.30041218820806304
- 0.2077408734320156
- -72.96600550775719
whill_local_position_xyz:
- 27.096004395789915
- 88.53739625585959
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 0.05818528361335634
whill_steering: 0.02
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 8.14074074074074
- 8.318518518518518
sim_time: 97.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00020978865102162824
- -0.001898932676200613
- 0.004458790927661215
wit_linear_acceleration_xyz:
- -0.0021690336713054655
- 0.06066586109679463
- 9.7915200066814
wit_magnetic_field_xyz:
- 15.164699076167752
- 22.746041751107846
- -30.048178910420184
sim_true_position_xy:
- 63.36270855145647
- -19.37577890489344
sim_true_heading: -1.2734200798285293
sim_true_latitude: 34.694825339192334
sim_true_longitude: 137.42069153785872
sim_true_wheel_angular_velo:
- 8.251353621567906
- 8.281475424053511
sim_gnss_error_en:
- -0.7194629547496794
- 1.2061807759997993
sim_target_speed: 1.25
sim_obstacle: person
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.02
- 0.99
sim_perturbation: ''
