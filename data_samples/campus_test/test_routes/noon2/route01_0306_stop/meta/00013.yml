ublox_latitude: 34.6942537
ublox_longitude: 137.4206995
wit_EKF_rpy:
- 0.08625690245219023
- 0.03337547617281363
- -160.75472591958183
whill_local_position_xyz:
- 39.53809887588672
- 56.35137024807483
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.577131090340964
whill_steering: 0.01
whill_throttle: 1.0
whill_LR_wheel_angular_velo:
- 8.081481481481482
- 8.096296296296297
sim_time: 79.75
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- 0.00018634222582323683
- -0.0032467653477594796
- 0.025451667024606283
wit_linear_acceleration_xyz:
- 0.10540927795545726
- 0.046571987122131585
- 9.788341788827827
wit_magnetic_field_xyz:
- -22.310852336765485
- -1.6334816385319686
- -31.40986682053288
sim_true_position_xy:
- 62.879539784020245
- -81.8323408104007
sim_true_heading: -2.8293409673310017
sim_true_latitude: 34.694262337769594
sim_true_longitude: 137.42068625992852
sim_true_wheel_angular_velo:
- 8.030478491779919
- 8.111509258046437
sim_gnss_error_en:
- 1.2162421932952716
- -0.9531722209905837
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.01
- 1.0
sim_perturbation: ''
