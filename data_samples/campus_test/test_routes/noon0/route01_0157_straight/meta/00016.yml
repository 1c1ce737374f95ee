ublox_latitude: 34.6946524
ublox_longitude: 137.4205398
wit_EKF_rpy:
- 0.09652362958387795
- -0.03491565515823243
- -159.17113175856835
whill_local_position_xyz:
- 38.9797487998543
- 9.84661673821005
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5862713875189187
whill_steering: -0.04
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.222222222222223
- 8.244444444444445
sim_time: 43.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.003965431001551289
- -0.0027518467385008443
- 0.024785008914222285
wit_linear_acceleration_xyz:
- -0.005168491678325999
- 0.04560226392757458
- 9.751685480294126
wit_magnetic_field_xyz:
- -22.96270732328311
- -0.73578325758649
- -31.011342069509297
sim_true_position_xy:
- 49.30182702962531
- -37.628822388788926
sim_true_heading: -2.8041308914351117
sim_true_latitude: 34.69466080177636
sim_true_longitude: 137.42053807694145
sim_true_wheel_angular_velo:
- 8.233993150612005
- 8.300570178766923
sim_gnss_error_en:
- 0.15550167618133307
- -0.9272745028834436
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- -0.04
- 1.0
sim_perturbation: ''
