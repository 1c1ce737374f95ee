ublox_latitude: 34.6942616
ublox_longitude: 137.4207025
wit_EKF_rpy:
- 0.14014174958501924
- 0.12326571482910081
- -161.5386048228193
whill_local_position_xyz:
- 39.53783060907959
- 55.75426386950977
- 0.0
whill_local_orientation_rpy:
- 0.0
- 0.0
- 1.5634674312784531
whill_steering: 0.03
whill_throttle: 0.99
whill_LR_wheel_angular_velo:
- 7.770370370370371
- 7.800000000000001
sim_time: 79.25
ublox_fix_type: 3d_sbas
ublox_h_acc: 0.8493
wit_angular_velocity_xyz:
- -0.0005617198452608991
- -0.0019091784186143841
- 0.027873970846001257
wit_linear_acceleration_xyz:
- 0.1233981657741501
- 0.05741380641397906
- 9.782586150615403
wit_magnetic_field_xyz:
- -22.22908452080564
- -2.6066918806820754
- -31.06412388282557
sim_true_position_xy:
- 62.70051630570546
- -81.26488006451589
sim_true_heading: -2.842893952111954
sim_true_latitude: 34.69426745303554
sim_true_longitude: 137.42068430612932
sim_true_wheel_angular_velo:
- 7.729447954761891
- 7.816094639860158
sim_gnss_error_en:
- 1.6652483454889024
- -0.6502263092036241
sim_target_speed: 1.25
sim_obstacle: ''
sim_collision: false
sim_off_road: false
sim_executed_steering_throttle:
- 0.03
- 0.99
sim_perturbation: ''
