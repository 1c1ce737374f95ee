ublox_latitude: 34.6944735
ublox_longitude: 137.4205662
wit_EKF_rpy:
- -0.12018824533234747
- 0.1573719417577931
- 15.601393122624055
whill_local_position_xyz:
- 7.701480282296532
- 55.01876433459457
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.618352336539726
whill_steering: 0.04
whill_throttle: 0.98
whill_LR_wheel_angular_velo:
- 8.244444444444445
- 8.340740740740742
sim_time: 55.5
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.001545004368198862
- 0.0008964717934029096
- 0.01737458022340276
wit_linear_acceleration_xyz:
- -0.015911124535737974
- 0.001804169032362326
- 9.838175334713942
wit_magnetic_field_xyz:
- 41.46309289580778
- -10.35809281261732
- -32.60200581829766
sim_true_position_xy:
- 52.19838513886368
- -57.080588630841625
sim_true_heading: 0.28822260230614427
sim_true_latitude: 34.69448545780552
sim_true_longitude: 137.4205696885872
sim_true_wheel_angular_velo:
- 8.238270086763492
- 8.299630917864208
sim_gnss_error_en:
- -0.3216166330605021
- -1.3294887620760956
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.04
- 0.98
sim_perturbation: ''
